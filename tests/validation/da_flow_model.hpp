// A self-contained GEO force model for the DA flow-expansion test and benchmark, templated on the
// scalar so that both the state and the time may be DA numbers (seed-000 eqs. 4.16-4.17): the
// project's spherical-harmonic field (sk/env, EGM96 3x3) in a frame rotating uniformly about z,
// Sun and Moon as point masses on circular orbits, and cannonball SRP without shadow (a shadow
// switch is not differentiable). It stands in for sk::Dynamics until that takes a DA time argument;
// the truth of every check is a double propagation of this same model.
#pragma once

#include <cmath>
#include <memory>

#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"
#include "sk/env/gravity_harmonics.hpp"
#include "sk/env/gravity_model.hpp"

namespace sk::da_flow {

struct GeoArcModel {
  std::shared_ptr<const SphericalHarmonicGravity> field =
      std::make_shared<const SphericalHarmonicGravity>(default_gravity_model(), 3, 3);
  double theta0 = 0.0;                      // Earth rotation angle at t = 0, rad
  double cr_area_over_mass = 1.5 * 100.0 / 3000.0;  // seed-000 §1: C_r = 1.5, A = 100 m², m = 3000 kg
  double sun_longitude0 = 280.0 * constants::deg;   // early January
  double moon_argument0 = 40.0 * constants::deg;
  double obliquity = 23.44 * constants::deg;
  double moon_inclination = (23.44 + 5.145) * constants::deg;  // to the equator, node fixed at 0

  template <class T>
  Vec3<T> sun(const T& t) const {
    using std::cos;
    using std::sin;
    const T l = sun_longitude0 + (constants::two_pi / (365.25636 * 86400.0)) * t;
    const double au = constants::astronomical_unit;
    return Vec3<T>(au * cos(l), au * cos(obliquity) * sin(l), au * std::sin(obliquity) * sin(l));
  }

  template <class T>
  Vec3<T> moon(const T& t) const {
    using std::cos;
    using std::sin;
    const T u = moon_argument0 + (constants::two_pi / (27.321661 * 86400.0)) * t;
    const double a = 384400e3;
    return Vec3<T>(a * cos(u), a * std::cos(moon_inclination) * sin(u),
                   a * std::sin(moon_inclination) * sin(u));
  }

  // |x|^-3 as one power series (cheaper in DA than sqrt, product and reciprocal).
  template <class T>
  static T inverse_cube(const Vec3<T>& x) {
    using std::pow;
    return pow(x.squaredNorm(), -1.5);
  }

  template <class T>
  static Vec3<T> third_body(const Vec3<T>& r, const Vec3<T>& body, double gm) {
    const Vec3<T> d = body - r;
    return Vec3<T>(gm * (d * inverse_cube(d) - body * inverse_cube(body)));
  }

  // [v, a] at time t (s from the arc's reference) for y = [r, v] (GCRF-like inertial frame, m, m/s).
  template <class T>
  Vec6<T> derivative(const T& t, const Vec6<T>& y) const {
    using std::cos;
    using std::sin;
    const Vec3<T> r = y.template head<3>();
    const T theta = theta0 + constants::earth_rotation_rate * t;
    const T c = cos(theta), s = sin(theta);
    const Vec3<T> r_bf(c * r[0] + s * r[1], c * r[1] - s * r[0], r[2]);
    const Vec3<T> a_bf = field->acceleration(r_bf);
    Vec3<T> a(c * a_bf[0] - s * a_bf[1], s * a_bf[0] + c * a_bf[1], a_bf[2]);
    const Vec3<T> r_sun = sun(t);
    a += third_body(r, r_sun, constants::gm_sun);
    a += third_body(r, moon(t), constants::gm_moon);
    const Vec3<T> from_sun = r - r_sun;
    const double au2 = constants::astronomical_unit * constants::astronomical_unit;
    a += ((constants::solar_pressure_1au * cr_area_over_mass * au2) * inverse_cube(from_sun)) * from_sun;
    Vec6<T> dy;
    dy << y.template tail<3>(), a;
    return dy;
  }
};

// The GEO state at longitude lon (rad) over the rotating frame at t = 0, on a circular orbit.
inline Vec6d geo_state(double lon, double theta0 = 0.0) {
  const double a = std::cbrt(constants::gm_earth / (constants::earth_rotation_rate *
                                                    constants::earth_rotation_rate));
  const double u = lon + theta0, n = constants::earth_rotation_rate;
  Vec6d y;
  y << a * std::cos(u), a * std::sin(u), 0.0, -a * n * std::sin(u), a * n * std::cos(u), 0.0;
  return y;
}

}  // namespace sk::da_flow
