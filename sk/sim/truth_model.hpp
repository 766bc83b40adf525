// The truth side of the closed-loop GEO simulations (conventional and convex planners): the force
// model of a scenario (seed-002 Table 2.4), its initial state, and the orbit-determination error
// model (seed-002 Table 2.5). Internal to sk/sim (also used by validation tests).
#pragma once

#include <memory>
#include <random>
#include <vector>

#include "sk/dynamics/dynamics.hpp"
#include "sk/dynamics/earth_rotation.hpp"
#include "sk/geo/slot_centre_tables.hpp"
#include "sk/sim/geo_scenario.hpp"
#include "sk/sim/slot_frame.hpp"

namespace sk::sim::detail {

// The truth force model of the scenario (seed-002 Table 2.4). srp_scale multiplies C_R (the SRP
// modelling error of §2.8; 1 for the planner's nominal model).
Dynamics make_dynamics(const GeoScenario& s, std::shared_ptr<const EarthRotation> rotation,
                       double srp_scale = 1.0);

// The SRP modelling error of seed-002 §2.8: one factor per run, 1 + U(−b, b) with b =
// errors.srp_scale_bound, from a stream of its own (seed + 2); 1 without the error.
double srp_scale_factor(const ErrorSettings& errors, std::uint64_t seed);

// The initial truth state (GCRF) from the scenario's synchronous elements. Mean initial elements
// (GeoScenario::initial_elements_mean) become osculating by adding x^o2m of the epoch from
// `tables` (required then), with e put on the SPP circle towards `sun_right_ascension` when
// initial_e_on_spp_circle is set.
Vec6d initial_state(const GeoScenario& s, const SlotFrame& frame,
                    const geo::SlotCentreTables* tables = nullptr, double sun_right_ascension = 0.0);

// Orbit determination: the true state, plus (covariance model) an RTN error drawn from N(0, C).
class OrbitDetermination {
 public:
  OrbitDetermination(const OrbitDeterminationSettings& settings, std::uint64_t seed);
  Vec6d estimate(const Vec6d& truth);

 private:
  OrbitDeterminationSettings settings_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Mat6d cholesky_ = Mat6d::Zero();
};

}  // namespace sk::sim::detail
