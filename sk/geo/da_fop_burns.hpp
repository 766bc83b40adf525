// The bang-bang arc of the fuel-optimal problem (Carcano 2022 ch. 4, sk/geo/da_fuel_optimal.hpp) as
// finite burns for the closed loop: each ON arc between two roots of the switching function is cut
// into equal pieces of at most `piece_duration`, each at the thruster's full thrust (the FOP's T_max)
// along the mean of the optimal direction α̂ = −Bᵀλ_v/|Bᵀλ_v| over the piece (Simpson's rule on the
// GCRF direction), with Δv = T/m over the piece at the running mass.
#pragma once

#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/geo/da_fuel_optimal.hpp"
#include "sk/maneuver/burn.hpp"
#include "sk/maneuver/thruster_layout.hpp"

namespace sk::geo {

// The state z of the bang-bang arc at model time t (within [times.front(), times.back()]): one RKF7(8)
// step from the node before t, with the throttle of that segment.
Vec14d fop_state_at(const SeedModel& m, const FopConstants& k, const FopArc& arc, double t);

// The ON windows [start, end] (model time) of a bang-bang arc.
std::vector<std::pair<double, double>> fop_on_windows(const FopConstants& k, const FopArc& arc);

// Burns of the bang-bang arc flown from `mass` kg by the layout's thruster `thruster_index` (its
// thrust is the arc's T_max). Pieces shorter than the thruster's minimum on-time are dropped (in
// ManeuverPlan::dropped).
maneuver::ManeuverPlan fop_burns(const SeedModel& m, const FopArc& arc, double mass, const FopSettings& s,
                                 const maneuver::Thruster& thruster, int thruster_index, double piece_duration);

}  // namespace sk::geo
