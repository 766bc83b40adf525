// Solid-Earth tides as corrections ΔC̄_nm, ΔS̄_nm of the geopotential (Cavallari 2019 §1.3, "small
// forces": the truth of CNES's simulator models the solid tides as time-varying ΔC_lm, ΔS_lm).
// Step 1 of the IERS Conventions 2010 §6.2.1 (the same as IERS 2003 §6.1), frequency-independent,
// degrees 2 and 3, from the Sun and the Moon (IERS 2010 eq. 6.6):
//   ΔC̄_nm − i ΔS̄_nm = k_nm/(2n+1) Σ_j (GM_j/GM_⊕)(R_⊕/r_j)^(n+1) P̄_nm(sin Φ_j) e^(−i m λ_j),
// with Φ_j, λ_j the body's geocentric latitude and east longitude in ITRF and P̄_nm the fully
// normalised Legendre functions (no Condon–Shortley phase, as the gravity files). The Love numbers
// default to Cavallari 2019 §1.3's Zhu 1991 values for degree 2 (k20 = 0.299, k21 = 0.300,
// k22 = 0.302) and to IERS 2010 Table 6.3 (elastic) for degree 3 (0.093, 0.093, 0.093, 0.094).
// Left out, as in Cavallari 2019 (which drops l ≥ 4): the degree-4 terms of eq. 6.7, the
// frequency-dependent step 2 (Table 6.1 of the thesis, Tables 6.5a–c of IERS 2010) and the
// permanent-tide offset (the field keeps the tide system of its file).
// The acceleration is the gradient of that degree-3 field (the library's spherical-harmonic
// evaluator), in ITRF and rotated back to GCRF.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"
#include "sk/dynamics/force_model.hpp"

namespace sk {

struct SolidEarthTideSettings {
  double k20 = 0.299, k21 = 0.300, k22 = 0.302;              // Cavallari 2019 §1.3 (Zhu 1991)
  double k30 = 0.093, k31 = 0.093, k32 = 0.093, k33 = 0.094;  // IERS 2010 Table 6.3
  bool sun = true, moon = true;  // which bodies raise the tide
  double gm_earth = constants::gm_earth;
  double radius = constants::earth_radius;  // R_⊕ of the coefficients (the gravity field's)
  double gm_sun = constants::gm_sun, gm_moon = constants::gm_moon;
  double love(int n, int m) const;
};

// ΔC̄_nm, ΔS̄_nm for n = 2, 3 (index [n][m]; the other entries zero).
struct TideCoefficients {
  std::array<std::array<double, 4>, 4> dc{}, ds{};
};

// Fully normalised P̄_nm(sin φ) for n ≤ 3 (closed forms).
double normalized_legendre(int n, int m, double sin_phi);

// Eq. 6.6 for the given bodies' ITRF positions (m); a body not wanted by the settings is skipped.
TideCoefficients solid_earth_tide_coefficients(const Vec3d& sun_itrf, const Vec3d& moon_itrf,
                                               const SolidEarthTideSettings& settings = {});

// The acceleration (m/s², in the frame of r) of the field ΔC̄/ΔS̄ at r given in ITRF.
Vec3d tide_field_acceleration(const TideCoefficients& c, const Vec3d& r_itrf, const SolidEarthTideSettings& settings,
                              Mat3d* gradient = nullptr);

// The force component: ForceKind::Other, needs the rotation, the Sun and the Moon. In DA the
// coefficients are frozen at the constant part's time (they vary over hours, the DA expansions of
// this library over one step) and the field is expanded in the DA position.
class SolidEarthTides final : public ForceModel {
 public:
  explicit SolidEarthTides(SolidEarthTideSettings settings = {});
  const SolidEarthTideSettings& settings() const { return settings_; }
  TideCoefficients coefficients(const DynamicsEnvironment& env) const;
  ForceKind kind() const override { return ForceKind::Other; }
  std::string name() const override { return "solid_earth_tides"; }
  EnvironmentNeeds needs() const override { return {.rotation = true, .sun = settings_.sun, .moon = settings_.moon}; }
  void check(const Dynamics& d) const override;
  Vec3d acceleration(const Dynamics&, const DynamicsEnvironment& env, const Vec3d& r, const Vec3d&, double) const override;
  void add_acceleration(const Dynamics&, DaEvaluation& e, Vec3<da::DA>& a) const override;
  void add_gradient(const Dynamics&, const DynamicsEnvironment& env, const Vec3d& r, const Vec3d&, double, Mat3d& g,
                    Mat3d&) const override;

 private:
  SolidEarthTideSettings settings_;
};

}  // namespace sk
