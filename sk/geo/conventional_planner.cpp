#include "sk/geo/conventional_planner.hpp"

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/geo/slot.hpp"

namespace sk::geo {

namespace {
const double n_geo = constants::earth_sidereal_rate;
}

double geostationary_radius() { return std::cbrt(constants::gm_earth / (n_geo * n_geo)); }
double geostationary_speed() { return n_geo * geostationary_radius(); }

NorthSouthImpulse north_south_impulse(double d_ix, double d_iy) {
  const double di = std::hypot(d_ix, d_iy);
  NorthSouthImpulse out;
  out.delta_v = geostationary_speed() * di;
  out.right_ascension = di > 0.0 ? wrap_two_pi(std::atan2(d_iy, d_ix)) : 0.0;
  return out;
}

EastWestImpulses east_west_impulses(double d_ex, double d_ey, double d_L, double s,
                                    double cycle_duration, double alpha_0) {
  const double de = std::hypot(d_ex, d_ey);
  const double v = geostationary_speed();
  EastWestImpulses out;
  // With no eccentricity correction the location is free; keep the first orbit start.
  out.alpha_1 = de > 0.0 ? wrap_two_pi(std::atan2(s * d_ey, s * d_ex)) : wrap_two_pi(alpha_0);
  out.alpha_2 = wrap_two_pi(out.alpha_1 + constants::pi);
  out.time_1 = wrap_two_pi(out.alpha_1 - alpha_0) / n_geo;
  out.time_2 = out.time_1 + constants::pi / n_geo;
  out.dt_1 = cycle_duration - out.time_1;          // (4.9)
  out.dt_2 = out.dt_1 - constants::pi / n_geo;     // (4.10)
  if (!(out.dt_2 > 0.0))
    throw Error("east-west cycle of " + std::to_string(cycle_duration) +
                " s is too short for two impulses half an orbit apart");
  const double k = -v / (out.dt_1 + out.dt_2);
  out.delta_v_1 = k * (d_L / (3.0 * n_geo) - 0.5 * s * out.dt_2 * de);  // (4.7)
  out.delta_v_2 = k * (d_L / (3.0 * n_geo) + 0.5 * s * out.dt_1 * de);  // (4.8)
  return out;
}

maneuver::ImpulsiveBurn plan_north_south(const Predictor& predictor, const PlanningGeometry& geometry,
                                         const maneuver::ThrusterLayout& layout,
                                         const ConventionalPlannerSettings& settings,
                                         const Epoch& window_start) {
  const Epoch target = window_start + settings.ns_target_delay;
  const orbit::SynchronousElements predicted = predictor.mean_elements(target);
  const NorthSouthImpulse ns = north_south_impulse(-predicted.ix, -predicted.iy);
  const double alpha_0 = geometry.slot_right_ascension(window_start);

  maneuver::ImpulsiveBurn burn;
  burn.purpose = "NS";
  burn.delta_v = ns.delta_v;
  burn.thruster = layout.index_of("N");
  double delay = wrap_two_pi(ns.right_ascension - alpha_0) / n_geo;
  if (settings.use_south_thruster) {
    // A South impulse half an orbit away gives the same Δi.
    const double south_delay = wrap_two_pi(ns.right_ascension + constants::pi - alpha_0) / n_geo;
    if (south_delay < delay) {
      delay = south_delay;
      burn.thruster = layout.index_of("S");
    }
  }
  burn.epoch = window_start + delay;
  check_finite(burn.delta_v, "north-south impulse");
  return burn;
}

std::vector<maneuver::ImpulsiveBurn> plan_east_west(const Predictor& predictor,
                                                    const PlanningGeometry& geometry,
                                                    const maneuver::ThrusterLayout& layout,
                                                    const ConventionalPlannerSettings& settings,
                                                    const Epoch& window_start) {
  const Epoch target = window_start + settings.ew_cycle_duration;
  const orbit::SynchronousElements predicted = predictor.mean_elements(target);
  const double sun = geometry.sun_right_ascension(target);
  const double d_ex = settings.spp_radius * std::cos(sun) - predicted.ex;
  const double d_ey = settings.spp_radius * std::sin(sun) - predicted.ey;
  const double d_L = -predicted.dL;
  const double s = settings.longitude_acceleration_sign >= 0.0 ? 1.0 : -1.0;
  const EastWestImpulses ew = east_west_impulses(d_ex, d_ey, d_L, s, settings.ew_cycle_duration,
                                                 geometry.slot_right_ascension(window_start));
  const int east = layout.index_of("E");
  const int west = layout.index_of("W");
  std::vector<maneuver::ImpulsiveBurn> burns;
  for (auto [dv, t] : {std::pair{ew.delta_v_1, ew.time_1}, std::pair{ew.delta_v_2, ew.time_2}}) {
    check_finite(dv, "east-west impulse");
    burns.push_back({dv >= 0.0 ? east : west, window_start + t, std::abs(dv), "EW"});
  }
  return burns;
}

}  // namespace sk::geo
