// The conventional impulsive station-keeping planner used as baseline by seed-002 (§4.1.2, after
// Eckstein 1990): one north–south inclination impulse, eqs. (4.1)–(4.3), and two east–west impulses
// half an orbit apart, eqs. (4.4)–(4.10), steering the mean eccentricity onto the sun-pointing-
// perigee circle and the mean longitude to the slot centre at the end of the EW cycle. The targets
// come from a prediction of the uncontrolled mean elements (a Predictor given by the caller), so the
// planner does not know which propagator is used.
#pragma once

#include <functional>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/maneuver/burn.hpp"
#include "sk/maneuver/thruster_layout.hpp"
#include "sk/orbit/states.hpp"

namespace sk::geo {

// Mean synchronous elements (seed-002 eq. 2.6, relative to the slot) of the uncontrolled trajectory
// that starts from the latest orbit determination.
class Predictor {
 public:
  virtual ~Predictor() = default;
  virtual orbit::SynchronousElements mean_elements(const Epoch& epoch) const = 0;
};

// Geometry the planner needs besides the prediction.
struct PlanningGeometry {
  std::function<double(const Epoch&)> slot_right_ascension;  // α(t), rad (seed-002 eq. 2.12)
  std::function<double(const Epoch&)> sun_right_ascension;   // rad, for the SPP target
};

// ---- the closed-form equations -------------------------------------------------------------

struct NorthSouthImpulse {
  double delta_v = 0.0;          // m/s along +N, eq. (4.1)
  double right_ascension = 0.0;  // α_NS, eqs. (4.2)–(4.3), rad in [0, 2π)
};
// Δi = desired change of (i_x, i_y); n_geo a_geo is the velocity of the ideal GEO orbit.
NorthSouthImpulse north_south_impulse(double d_ix, double d_iy);

struct EastWestImpulses {
  double delta_v_1 = 0.0, delta_v_2 = 0.0;  // m/s, signed along +T, eqs. (4.7)–(4.8)
  double alpha_1 = 0.0, alpha_2 = 0.0;      // right ascensions, eqs. (4.4)–(4.6), [0, 2π)
  double time_1 = 0.0, time_2 = 0.0;        // s after the cycle start of the two impulses
  double dt_1 = 0.0, dt_2 = 0.0;            // s from each impulse to the cycle end, (4.9)–(4.10)
};
// d_ex, d_ey, d_L: desired changes of e and of the mean longitude at the cycle end; s: sign of the
// geopotential longitude acceleration (±1); cycle_duration: Δt_MC from the cycle start, at which
// the slot right ascension is alpha_0. Throws sk::Error when the second impulse would fall after
// the cycle end (cycle shorter than one orbit).
EastWestImpulses east_west_impulses(double d_ex, double d_ey, double d_L, double s,
                                    double cycle_duration, double alpha_0);

// ---- the planner on a schedule --------------------------------------------------------------

struct ConventionalPlannerSettings {
  double spp_radius = 2.0e-4;       // mean eccentricity circle radius of the SPP strategy
  double longitude_acceleration_sign = 1.0;  // s of eq. (4.4), e.g. sign of j22_longitude_acceleration
  // NS: target mean i = 0 at the end of the NS day (window start + ns_target_delay).
  double ns_target_delay = 86400.0;  // s
  // EW: target mean ΔL = 0 and e on the SPP circle at window start + ew_cycle_duration.
  double ew_cycle_duration = 7.0 * 86400.0;  // s
  bool use_south_thruster = false;  // seed-002 §4.4.1 uses the North thruster only
};

// One NS impulse in the first orbit after window_start (thruster N, or S half an orbit away when
// that comes first and use_south_thruster is set).
maneuver::ImpulsiveBurn plan_north_south(const Predictor& predictor, const PlanningGeometry& geometry,
                                         const maneuver::ThrusterLayout& layout,
                                         const ConventionalPlannerSettings& settings,
                                         const Epoch& window_start);

// Two EW impulses (thrusters E / W by sign) in the first orbit after window_start.
std::vector<maneuver::ImpulsiveBurn> plan_east_west(const Predictor& predictor,
                                                    const PlanningGeometry& geometry,
                                                    const maneuver::ThrusterLayout& layout,
                                                    const ConventionalPlannerSettings& settings,
                                                    const Epoch& window_start);

// Speed of the ideal geostationary orbit n_geo a_geo (3074.66 m/s), a_geo = (μ/n_geo²)^(1/3).
double geostationary_speed();
double geostationary_radius();

}  // namespace sk::geo
