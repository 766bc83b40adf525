// Spherical-harmonic gravity field coefficients as published (fully normalised, 4π convention) and
// the readers for the three file formats users bring: ICGEM .gfc (Barthelmes & Förste, ICGEM format
// 2011), the NGA EGM ASCII coefficient list (EGM96/EGM2008) and GMAT .cof — each plain or
// gzip-compressed.
#pragma once

#include <string>
#include <vector>

#include "sk/core/epoch.hpp"

namespace sk {

// One time-variable term of an ICGEM 1.0/2.0 model (records dot/trnd, acos, asin), added to C̄_nm,
// S̄_nm at epoch t as  trend: (c, s)·Δt,  cosine: (c, s)·cos(2πΔt/P),  sine: (c, s)·sin(2πΔt/P),
// with Δt = (t − t0) in Julian years (ICGEM format 2.0, §2; the formula in EIGEN-6S's header).
struct GravityTimeVariation {
  enum class Kind { trend, cosine, sine };
  int n = 0, m = 0;
  Kind kind = Kind::trend;
  double c = 0.0, s = 0.0;    // per year for a trend, amplitudes otherwise (fully normalised)
  double t0_mjd = 0.0;        // reference epoch (the file's yyyymmdd[.hhmm], taken as TT)
  double period_years = 0.0;  // cosine and sine only
};

// A gravity field as read from its source. Coefficients are fully normalised:
//   U = GM/r Σ_n (R/r)^n Σ_m P̄_nm(sin φ) (C̄_nm cos mλ + S̄_nm sin mλ),
// with P̄_nm = N_nm P_nm (no Condon–Shortley phase) and N_nm from normalisation_factor().
// The tide system is the one the source states ("tide_free", "zero_tide", "mean_tide"), or
// "unknown" when the source is silent; no permanent-tide conversion is applied.
struct GravityModel {
  std::string name;
  double gm = 0.0;      // m³/s²
  double radius = 0.0;  // reference radius R, m
  std::string tide_system = "unknown";
  int max_degree = 0;
  int max_order = 0;
  // Facts about the source a user should know (assumed constants, time-variable terms, ...).
  std::vector<std::string> notes;
  // ICGEM time-variable terms; the coefficients above are then the gfct values (mean field at t0).
  // Empty for a static model. Apply them with gravity_model_at_epoch().
  std::vector<GravityTimeVariation> time_variations;

  GravityModel() = default;
  // A field with all coefficients zero except C̄_00 = 1.
  GravityModel(std::string name, double gm, double radius, std::string tide_system, int max_degree,
               int max_order);

  double c(int n, int m) const { return c_[index(n, m)]; }
  double s(int n, int m) const { return s_[index(n, m)]; }
  void set(int n, int m, double c_bar, double s_bar);

 private:
  // Row-major lower triangle n(n+1)/2 + m; bounds are checked because a wrong index here is silent.
  std::size_t index(int n, int m) const;
  std::vector<double> c_;
  std::vector<double> s_;
};

// N_nm = sqrt((2 − δ_m0)(2n+1)(n−m)!/(n+m)!), so that C_nm(unnormalised) = N_nm C̄_nm.
// Accurate to a few ulp for n ≤ 150 (the factorial ratio is formed in long double).
double normalisation_factor(int n, int m);

// The model with its time-variable terms evaluated at `epoch` (coefficients only; time_variations
// cleared). A static model is returned unchanged.
GravityModel gravity_model_at_epoch(const GravityModel& model, const Epoch& epoch);

// Reads an ICGEM (.gfc), EGM ASCII or GMAT .cof file, plain or gzip (detected from the content,
// not the name). Throws sk::InputError(file, line, key, message) on anything it cannot accept.
// ICGEM: GM, radius, tide system and normalisation from the header; "unnormalized" files are
//   converted to fully normalised; any other norm is rejected. Time-variable terms (gfct's t0,
//   trnd/dot/acos/asin) are validated but not applied: the static part (gfc, gfct) is returned and
//   a note says so.
// EGM ASCII: no header exists; GM = 3.986004415e14 m³/s² and R = 6378136.3 m (the defining
//   constants of both EGM96 and EGM2008) are assumed and noted, tide system "unknown".
// GMAT .cof: GM and R from the POTFIELD record (SI), coefficients fully normalised as GMAT uses
//   them, tide system "unknown".
GravityModel read_gravity_model(const std::string& path);

// The embedded default field: EGM96 (Lemoine et al. 1998, NASA/TP-1998-206861) to degree and
// order 10, tide-free, GM = 3.986004415e14 m³/s², R = 6378136.3 m. Needs no file.
GravityModel default_gravity_model();

}  // namespace sk
