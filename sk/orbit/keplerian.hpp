// Classical (Keplerian) elements ↔ inertial Cartesian state for the two-body problem, elliptic and
// hyperbolic (Vallado, "Fundamentals of Astrodynamics and Applications", 4th ed., Algorithms 9 and
// 10; Curtis, "Orbital Mechanics for Engineering Students", Algorithms 4.2 and 4.5). Templated on
// the scalar type; branch decisions (circular, equatorial) use constant_part().
#pragma once

#include <cmath>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/orbit/errors.hpp"
#include "sk/orbit/scalar.hpp"
#include "sk/orbit/states.hpp"

namespace sk::orbit {

// Below these values the node (sin i) or the periapsis (e) is taken as undefined and set to 0 as
// documented on KeplerianElements. 1e-14 is a few hundred ulps above the rounding noise of a state
// built from exactly circular or equatorial elements, and 0.4 nm at GEO radius.
inline constexpr double circular_eccentricity_threshold = 1e-14;
inline constexpr double equatorial_sine_threshold = 1e-14;

template <class T>
CartesianState<T> keplerian_to_cartesian(const KeplerianElements<T>& k,
                                         double mu = constants::gm_earth) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const double a0 = constant_part(k.a);
  const double e0 = constant_part(k.e);
  if (!(e0 >= 0.0) || !std::isfinite(a0) || !std::isfinite(e0)) {
    throw_input_error("eccentricity", "Keplerian elements need a finite a and e >= 0");
  }
  if (!std::isfinite(constant_part(k.i)) || !std::isfinite(constant_part(k.raan)) ||
      !std::isfinite(constant_part(k.argp)) || !std::isfinite(constant_part(k.true_anomaly))) {
    throw_input_error("angles", "Keplerian angles must be finite");
  }
  if (std::abs(e0 - 1.0) < 1e-12) {
    throw_input_error("eccentricity", "parabolic orbits (e = 1) are not supported");
  }
  if ((e0 < 1.0 && !(a0 > 0.0)) || (e0 > 1.0 && !(a0 < 0.0))) {
    throw_input_error("semi_major_axis",
                      "a must be > 0 for e < 1 and < 0 for e > 1, got a = " + std::to_string(a0));
  }
  const T p = k.a * (1.0 - k.e * k.e);
  const T cos_nu = cos(k.true_anomaly);
  const T sin_nu = sin(k.true_anomaly);
  const T one_plus_ecos = 1.0 + k.e * cos_nu;
  if (!(constant_part(one_plus_ecos) > 0.0)) {
    throw_input_error("true_anomaly", "true anomaly beyond the asymptote of the hyperbolic orbit");
  }
  const T radius = p / one_plus_ecos;

  const T cO = cos(k.raan), sO = sin(k.raan);
  const T cw = cos(k.argp), sw = sin(k.argp);
  const T ci = cos(k.i), si = sin(k.i);
  // Perifocal axes P (to periapsis) and Q (90° ahead in the orbit plane), in inertial coordinates.
  Vec3<T> P, Q;
  P << cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si;
  Q << -cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si;

  const T speed_scale = sqrt(mu / p);
  CartesianState<T> s;
  s.r = (radius * cos_nu) * P + (radius * sin_nu) * Q;
  s.v = (-speed_scale * sin_nu) * P + (speed_scale * (k.e + cos_nu)) * Q;
  return s;
}

template <class T>
KeplerianElements<T> cartesian_to_keplerian(const CartesianState<T>& s,
                                            double mu = constants::gm_earth) {
  using std::atan2;
  using std::sqrt;
  const Vec3<T>& r = s.r;
  const Vec3<T>& v = s.v;
  const T radius = sqrt(r.dot(r));
  const T v2 = v.dot(v);
  const Vec3<T> h = r.cross(v);
  const T h_norm = sqrt(h.dot(h));
  const double r0 = constant_part(radius);
  if (!std::isfinite(r0) || !std::isfinite(constant_part(v2)) || !(r0 > 0.0)) {
    throw_input_error("position", "Cartesian state must be finite with r != 0");
  }
  if (!(constant_part(h_norm) > 1e-14 * r0 * std::sqrt(constant_part(v2)))) {
    throw_input_error("velocity", "rectilinear motion (r parallel to v) has no orbit plane");
  }
  const T inv_a = 2.0 / radius - v2 / mu;  // vis-viva
  if (std::abs(constant_part(inv_a)) * r0 < 1e-12) {
    throw_input_error("velocity", "parabolic orbit (zero energy) is not supported");
  }

  KeplerianElements<T> k;
  k.a = 1.0 / inv_a;
  const Vec3<T> e_vec = ((v2 - mu / radius) * r - r.dot(v) * v) / T(mu);
  k.e = sqrt(e_vec.dot(e_vec));

  const T h_xy = sqrt(h(0) * h(0) + h(1) * h(1));
  k.i = atan2(h_xy, h(2));
  const Vec3<T> h_unit = h / h_norm;
  Vec3<T> node_dir;  // P axis of the orbit plane: the ascending node, or x when equatorial
  if (constant_part(h_xy) > equatorial_sine_threshold * constant_part(h_norm)) {
    k.raan = atan2(h(0), -h(1));
    node_dir << -h(1) / h_xy, h(0) / h_xy, T(0);
  } else {
    k.raan = T(0);
    node_dir << T(1), T(0), T(0);
  }
  const Vec3<T> node_normal = h_unit.cross(node_dir);  // in the plane, 90° ahead of node_dir
  const T arg_latitude = atan2(r.dot(node_normal), r.dot(node_dir));
  if (constant_part(k.e) > circular_eccentricity_threshold) {
    k.argp = atan2(e_vec.dot(node_normal), e_vec.dot(node_dir));
    k.true_anomaly = atan2(e_vec.cross(r).dot(h_unit), e_vec.dot(r));
  } else {
    k.argp = T(0);
    k.true_anomaly = arg_latitude;
  }
  return k;
}

}  // namespace sk::orbit
