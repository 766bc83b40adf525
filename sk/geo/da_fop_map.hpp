// The DA expansion of the bang-bang fuel-optimal arc about a numerical reference (Carcano 2022
// §4.3, eqs. 4.14–4.29), with the switching times as DA variables. 15 variables: δx0 (0..5), δm0 (6),
// δλ0 (7..12), δλ_m0 (13) and the time of the switch being crossed (14). Each segment between two
// switches is propagated in DA with a DA time span by the τ-rescaling of eqs. 4.16–4.17
// (t = t_a + τ (t_b − t_a), dz/dτ = (t_b − t_a) f(z, t), the Sun and Moon then follow the DA time);
// at each switch the map (ρ_i, identity) is inverted for δt_s,i and ρ_i = 0 imposed, and the state is
// composed with that expression so that slot 14 is free for the next switch (steps 2–4). At the end
// (x_f, λ_m(t_f)) is inverted for (δλ0, δλ_m0) (steps 5–6), which gives the corrected costates for
// any δx0 and target, and the switching times t_s,i = t̃_s,i + M_{ρi=0} (eq. 4.29). The number of
// switches is the reference's (the thesis does not treat a change of topology).
#pragma once

#include <vector>

#include "sk/da/map.hpp"
#include "sk/geo/da_fuel_optimal.hpp"

namespace sk::geo {

struct FopMap {
  int order = 0;
  double t0 = 0.0, duration = 0.0;   // model time of the start, seconds
  double mass = 0.0;                 // kg, the arc's initial mass (the mass unit)
  Vec6d start = Vec6d::Zero();       // x̃0 (model units)
  Vec6d costate0 = Vec6d::Zero();    // λ̃0
  double mass_costate0 = 0.0;        // λ̃_m0
  Vec6d final_state = Vec6d::Zero(); // x̃_f of the DA propagation's constant part
  double final_mass_costate = 0.0;   // λ̃_m(t_f) of the same
  bool starts_on = false;
  std::vector<double> switch_times;  // t̃_s,i (model time)
  // (δλ0, δλ_m0) in 15 slots: 0..5 δx0, 6 δm0, 7..12 δx_f = x_T − x̃_f, 13 δλ_mf = 0 − λ̃_mf, 14 unused.
  da::DAVector costate_law;
  // δt_s,i in 15 slots: 0..13 (δx0, δm0, δλ0, δλ_m0), 14 unused.
  da::DAVector switch_laws;
};

// Builds the order-k map about the converged bang-bang arc `reference` (from x0 at model time t0
// over `duration` seconds, initial mass `mass` kg); the DA segments use steps of at most
// settings.arc_step.
FopMap build_fop_map(const SeedModel& m, const FopArc& reference, double t0, double duration, const Vec6d& x0,
                     double mass, int order, const FopSettings& settings = {});

struct FopMapSolution {
  Vec6d costate0 = Vec6d::Zero();
  double mass_costate0 = 0.0;
  std::vector<double> switch_times;  // model time
};

// The corrected costates and switching times for the start x_C and target x_T (model units).
FopMapSolution evaluate_fop_map(const FopMap& map, const Vec6d& start, const Vec6d& target);

}  // namespace sk::geo
