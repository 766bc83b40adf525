// Burns and manoeuvre plans: what a planner returns and the simulator executes. An impulsive Δv
// (the conventional planner's output, de Bruijn 2017 §4.1.2) becomes a finite burn at the
// thruster's one qualified thrust level, centred on the impulse time (de Bruijn 2017 §4.3.3);
// burns shorter than the minimum on-time are dropped. The realisation error of the centred finite
// burn is de Bruijn 2017 eq. (4.56).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/maneuver/thruster_layout.hpp"

namespace sk::maneuver {

// What a burn is for: north–south or east–west station keeping, a collision-avoidance manoeuvre,
// or anything else (a planner's own bookkeeping).
enum class BurnPurpose { north_south, east_west, collision_avoidance, other };

std::string_view to_string(BurnPurpose purpose);  // "NS", "EW", "CAM", "other" (maneuvers.csv)
// The station-keeping purpose of a thruster's burns (acts_north_south of thruster_layout.hpp).
BurnPurpose station_keeping_purpose(const Thruster& thruster);

// One thruster firing at constant thrust along a direction fixed in RTN.
struct Burn {
  int thruster = 0;           // index into the ThrusterLayout
  std::string thruster_name;  // copy of the layout's name, for output files
  Epoch start;
  double duration = 0.0;      // s
  double thrust = 0.0;        // N
  double isp = 0.0;           // s, the thruster's specific impulse
  Vec3d direction_rtn = Vec3d::Zero();  // unit vector
  double delta_v = 0.0;       // m/s, the velocity change the burn is meant to give (≥ 0)
  BurnPurpose purpose = BurnPurpose::other;

  Epoch end() const { return start + duration; }
  Epoch centre() const { return start + 0.5 * duration; }
};

// A velocity impulse as a planner computes it: size and instant, on one thruster.
struct ImpulsiveBurn {
  int thruster = 0;
  Epoch epoch;         // instant of the impulse = centre of the finite burn
  double delta_v = 0;  // m/s, ≥ 0 (direction is the thruster's)
  BurnPurpose purpose = BurnPurpose::other;
};

// What a planner returns (sk/maneuver/planner.hpp) and the simulator executes.
struct ManeuverPlan {
  std::vector<Burn> burns;  // sorted by start epoch
  // Impulses that were not turned into burns because they were shorter than the minimum on-time.
  std::vector<ImpulsiveBurn> dropped;
  std::vector<std::string> warnings;          // e.g. constraints that needed slack
  std::map<std::string, double> diagnostics;  // planner-specific figures (planned ΔV, LP size, ...)
};

// The burn as the propagator executes it (constant thrust along a direction fixed in RTN).
FiniteBurn to_finite_burn(const Burn& burn);

// Duration of a burn giving `delta_v` at constant `thrust` from initial mass `mass`.
// Without mass depletion: m Δv / F. With it, the rocket equation at mass flow F/(Isp g0):
// t = (m Isp g0 / F)(1 − exp(−Δv / (Isp g0))), shorter by a fraction ≈ Δv / (2 Isp g0).
double burn_duration(double delta_v, double thrust, double mass, double isp, bool mass_depletion);

// Propellant used by a burn of this duration (F t / (Isp g0)); independent of mass depletion.
double propellant_mass(double duration, double thrust, double isp);

// Turns one impulse into a finite burn centred on the impulse time. Returns nothing when the burn
// would be shorter than the thruster's minimum on-time. Throws InputError for a negative or
// non-finite Δv, an unknown thruster or a non-positive mass.
std::optional<Burn> finite_burn_from_impulse(const ImpulsiveBurn& impulse,
                                             const ThrusterLayout& layout, double mass,
                                             bool mass_depletion);

// Converts all impulses (mass is reduced burn by burn when mass_depletion is set) and sorts the
// burns by start time. Throws sk::Error when two burns of the resulting plan overlap in time.
ManeuverPlan finite_plan_from_impulses(const std::vector<ImpulsiveBurn>& impulses,
                                       const ThrusterLayout& layout, double mass,
                                       bool mass_depletion);

// What is still to be flown from `from` on of these burns: a burn already over is left out, a burn
// under way at `from` is cut to its remainder (start `from`, its Δv in proportion to the time left),
// and, when `to` is given, a burn starting at or after `to` is left out. The order is kept.
std::vector<Burn> burns_remaining(const std::vector<Burn>& burns, const Epoch& from,
                                  const std::optional<Epoch>& to = std::nullopt);

// Relative loss of the sinusoidal (eccentricity, inclination) effect of a finite burn of arc
// Δα = n Δt against the impulse at its centre, de Bruijn 2017 eq. (4.56): (Δα − 2 sin(Δα/2)) / Δα.
double finite_burn_realisation_error(double arc);

}  // namespace sk::maneuver
