// Assessment of one conjunction from a CDM: encounter geometry, squared Mahalanobis distance,
// probability by each requested method, and warnings where a method's assumptions fail (the
// short-term usage check: straight-line relative motion and negligible velocity uncertainty over
// the encounter, Akella & Alfriend 2000 / Dani 2022 §2.2).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sk/conjunction/cdm.hpp"
#include "sk/conjunction/encounter.hpp"
#include "sk/conjunction/monte_carlo.hpp"
#include "sk/conjunction/probability_hall3d.hpp"
#include "sk/conjunction/sdmc.hpp"

namespace sk::conjunction {

// Monte Carlo samples accepted: 1e8 take about 80 s of CPU (0.77 s per 1e6 samples measured on
// ION_SCV8_vs_STARLINK_1233, one core) and give a 95 % interval of ±2e-4·√Pc; 2^64−1 would run for
// half a million years.
inline constexpr std::size_t max_monte_carlo_samples = 100'000'000;

// A message's COLLISION_PROBABILITY that differs from the computed one (same method when the
// message names one, else Foster) by more than this factor is flagged in the warnings.
inline constexpr double pc_consistency_factor = 10.0;

// Combined hard-body radii above this are refused: the largest structure in orbit (the ISS) spans
// 109 m, and far beyond the covariance scale the numerical methods stop agreeing (HBR 1e9 m gave
// foster 0.99994, alfano 0.081, coppola3d 0).
inline constexpr double max_hard_body_radius_m = 10000.0;

struct AssessmentOptions {
  // Also: alfano_strips, patera, alfriend, max_scaled, coppola3d, montecarlo, hall3d, sdmc.
  std::vector<std::string> methods = {"foster", "chan", "alfano", "max"};
  int chan_terms = 4;  // Dani 2022's truncation
  std::optional<double> hard_body_radius_m;  // overrides the message
  std::size_t monte_carlo_samples = 100000;
  std::uint64_t monte_carlo_seed = 20061992;  // also the seed of sdmc
  std::size_t sdmc_max_samples = 10'000'000;  // sdmc: the most samples drawn
  double sdmc_rel_accuracy = 0.1;             // sdmc: stop at this 95 % half-width / Pc; 0: all samples
  unsigned sdmc_threads = 0;                  // 0: all hardware threads
  std::function<void(double)> sdmc_progress;  // sdmc: SdmcOptions::progress (a terminal bar)
};

// Usage flags like NASA CARA's (UsageViolationPc2D and the 3D-Nc checks), with the reasons.
//  - pc2d_assumptions_fail: the short-term check below fails, or the linear-conjunction duration
//    (Coppola 2012b bounds, γ = 1e-16) exceeds 5 % of the shorter orbital period (CARA's
//    LowVelThreshold of its Monte Carlo tools).
//  - pc3d_assumptions_fail: Hall 3D's rate had not decayed at ±half an orbital period (the
//    encounter is not isolated within one orbit), its quadrature did not converge, or the
//    combined position σ exceeds 1 % of the orbit radius at the span's ends [D: the covariance is
//    then too large for a linearised transport about the mean].
//  - covariance_repaired: an object's 6×6 covariance was not positive definite and was repaired
//    by eigenvalue clipping (floor 1e-12·λ_max, eigenvectors kept; Hall 2021 and CARA clip too).
struct UsageFlags {
  bool pc2d_assumptions_fail = false;
  bool pc3d_assumptions_fail = false;
  bool covariance_repaired = false;
  double conjunction_duration_s = 0.0;  // Coppola 2012b linear bounds, γ = 1e-16
  double orbital_period_s = 0.0;        // the shorter of the two
  std::vector<std::string> reasons;
};

struct ShortTermCheck {
  double encounter_duration_s = 0.0;   // time to cross ±5σ of the combined covariance along v_rel
  double path_curvature_m = 0.0;       // largest two-body departure from the straight line in it
  double velocity_spread_m = 0.0;      // 1σ position growth from velocity uncertainty over it
  double smallest_scale_m = 0.0;       // min(HBR, σ_minor of the encounter plane)
  bool holds = true;
};

struct Assessment {
  std::string source;
  std::string tca;
  std::string primary, secondary;
  double miss_distance_m = 0.0;
  double relative_speed_mps = 0.0;
  double mahalanobis_sq = 0.0;
  double hard_body_radius_m = 0.0;
  std::string hard_body_radius_source;
  std::optional<double> cdm_pc;
  std::string cdm_pc_method;
  std::map<std::string, double> pc;
  std::optional<MonteCarloResult> monte_carlo;
  std::optional<Hall3dResult> hall3d;
  std::optional<SdmcResult> sdmc;
  UsageFlags usage;
  ShortTermCheck short_term;
  std::vector<std::string> warnings;
  std::vector<std::string> clamped;  // methods whose value fell outside [0, 1] and was clamped
  // report (issue #18) — begin: the encounter-plane geometry the probabilities came from, for the
  // report's plot of the miss vector, covariance ellipse and hard-body circle.
  Encounter2D encounter;
  // report (issue #18) — end
};

// The method names assess() takes, and the same as "foster, chan, …" for messages.
const std::vector<std::string>& known_methods();
std::string method_list();

// Throws InputError for options no assessment can use: no or unknown methods, a hard-body radius
// that is not a positive finite length, Chan terms outside 1..1000, Monte Carlo samples outside
// 1..max_monte_carlo_samples, SDMC samples outside 1..sdmc_max_samples or a relative accuracy
// outside [0, 1). assess() calls it; a batch calls it once before the first file.
void check_options(const AssessmentOptions& options);

// The message's states are in its REF_FRAME; an Earth-fixed frame (ITRF…) is turned into the
// inertial frame momentarily aligned with it by adding ω⊕×r to the velocities (a common rotation
// leaves every probability unchanged). Throws InputError for unusable messages (NaN state or
// covariance, no hard-body radius, different frames, no relative velocity). Probabilities above 1
// (or below 0) are clamped into [0, 1], listed in `clamped` and explained in the warnings; a NaN
// probability throws NumericalError.
Assessment assess(const Cdm& cdm, const AssessmentOptions& options = {});

// Object n (0 or 1) of a message as an inertial state and 6×6 covariance in SI units: an
// Earth-fixed frame made inertial (v += ω⊕×r), a NaN velocity block taken as zero, an indefinite
// covariance repaired by eigenvalue clipping (floor 1e-12·λ_max) with a warning appended.
ObjectState cdm_object_state(const Cdm& cdm, int n, std::vector<std::string>& warnings,
                             bool* repaired = nullptr);

ShortTermCheck short_term_check(const ObjectState& primary, const ObjectState& secondary,
                                const Encounter2D& encounter);

}  // namespace sk::conjunction
