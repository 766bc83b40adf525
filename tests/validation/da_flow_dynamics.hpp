// The one-day GEO arc of the DA flow-expansion test and benchmark (issue #3): the project's force-model
// composition sk::Dynamics with the EGM96 3x3 field in ITRF, Sun and Moon (Meeus series, cached),
// cannonball SRP with the conical Earth shadow, for the seed-000 §1 test satellite (3000 kg, 100 m²,
// C_r 1.5), and the equations of motion y' = f(t, y) of sk/propagate/equations_of_motion.hpp.
#pragma once

#include <cmath>
#include <memory>

#include "sk/core/constants.hpp"
#include "sk/core/frames.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/dynamics/ephemeris_cache.hpp"
#include "sk/env/gravity.hpp"
#include "sk/propagate/equations_of_motion.hpp"

namespace sk::da_flow {

// 2023-01-01 is outside the GEO eclipse seasons (equinox ± ~6 weeks): the satellite stays in full
// sunlight, so the illuminated fraction (evaluated in double at the constant part of the DA state,
// dynamics.hpp) is 1 for the nominal and every deviated trajectory, and the flow is smooth.
inline Epoch arc_start() { return Epoch::from_calendar(2023, 1, 1); }

// span: the longest time (s) after arc_start() the arc may reach (ephemeris and rotation caches).
inline Dynamics geo_arc_dynamics(double span) {
  const Epoch t0 = arc_start();
  const Epoch t1 = t0 + span;
  const GravityModel model = default_gravity_model();
  Dynamics d;
  d.reference_epoch = t0;
  d.central_gm = model.gm;
  d.gravity_field = std::make_shared<const SphericalHarmonicGravity>(model, 3, 3);
  d.earth_rotation = std::make_shared<const EarthRotation>(t0, t1, nullptr);
  d.ephemeris = std::make_shared<const CachedSunMoonEphemeris>(
      std::shared_ptr<const SunMoonEphemeris>(make_meeus_ephemeris()), t0, t1);
  d.sun_gravity = d.moon_gravity = d.solar_radiation_pressure = true;
  d.shadow = ShadowModel::Conical;
  d.spacecraft = {3000.0, 100.0, 1.5, 0.0, 2.2};
  validate(d);
  return d;
}

// At rest over geographic longitude lon (rad) on the equator at the GEO radius, in GCRF at arc_start().
inline Vec6d geo_state(double lon) {
  const double a_geo = 42164.12e3;  // seed-000 x_n radius (§2.5 / eq. 2.1)
  Vec6d itrf;
  itrf << a_geo * std::cos(lon), a_geo * std::sin(lon), 0.0, 0.0, 0.0, 0.0;
  return transform_state(itrf, Frame::ITRF, Frame::GCRF, arc_start());
}

// [v, a] at t (s after arc_start()) through sk::Dynamics, for a double or DA state.
template <class T>
Vec6<T> derivative(const Dynamics& d, double t, const Vec6<T>& y) {
  return propagate::orbit_derivative<T, 6>(d, t, y, {});
}

// [v, a] at a DA time t = t0 + δt (t0 its constant part): the environment (Earth rotation, Sun,
// Moon) follows δt to first order: the rotation angle at its rate, s + ṡ δt (sk::acceleration_expansion).
inline Vec6<da::DA> derivative(const Dynamics& d, const da::DA& t, const Vec6<da::DA>& y) {
  const DynamicsEnvironment env = environment_with_rates_at(d, t.cons());
  const da::DA dt = t - t.cons();  // constant part exactly 0
  Vec6<da::DA> dy;
  dy.head<3>() = y.tail<3>();
  dy.tail<3>() = acceleration_expansion(d, env, Vec3<da::DA>(y.head<3>()), Vec3<da::DA>(y.tail<3>()),
                                        da::DA(d.spacecraft.mass), {}, dt);
  return dy;
}

// The same model in double at t0 + dt: the environment of t0 extrapolated to first order (what the DA
// time expansion above represents), so that a map in a DA time can be checked against a direct
// propagation of one and the same model.
inline Vec6d derivative_linear_environment(const Dynamics& d, double t0, double dt, const Vec6d& y) {
  DynamicsEnvironment env = environment_with_rates_at(d, t0);
  env.gcrf_to_itrf = gcrf_to_itrf_along_time(env, dt);
  env.sun += env.sun_velocity * dt;
  env.moon += env.moon_velocity * dt;
  Vec6d dy;
  dy.head<3>() = y.tail<3>();
  dy.tail<3>() = acceleration(d, env, Vec3d(y.head<3>()), Vec3d(y.tail<3>()), d.spacecraft.mass);
  return dy;
}

}  // namespace sk::da_flow
