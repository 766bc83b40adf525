// Shadow functions, Montenbruck & Gill (2000) §3.4.2.
#include "sk/env/shadow.hpp"

#include <algorithm>
#include <cmath>

#include "sk/core/error.hpp"

namespace sk {

double shadow_fraction_cylindrical(const Vec3d& r_sat, const Vec3d& r_sun, double body_radius) {
  check_finite_all(r_sat, "shadow_fraction_cylindrical: r_sat");
  check_finite_all(r_sun, "shadow_fraction_cylindrical: r_sun");
  return cylindrical_switching_function(r_sat, r_sun, body_radius) < 0.0 ? 0.0 : 1.0;
}

double cylindrical_switching_function(const Vec3d& r_sat, const Vec3d& r_sun, double body_radius) {
  const Vec3d sun_direction = r_sun.normalized();
  const double along = r_sat.dot(sun_direction);
  if (along >= 0.0) return r_sat.norm() - body_radius;
  const double distance_from_axis = (r_sat - along * sun_direction).norm();
  return distance_from_axis - body_radius;
}

ShadowGeometry shadow_geometry(const Vec3d& r_sat, const Vec3d& r_sun,
                               const Vec3d& r_occulting_body, double body_radius,
                               double sun_radius) {
  check_finite_all(r_sat, "shadow_geometry: r_sat");
  check_finite_all(r_sun, "shadow_geometry: r_sun");
  check_finite_all(r_occulting_body, "shadow_geometry: r_occulting_body");
  const Vec3d to_body = r_occulting_body - r_sat;
  const Vec3d to_sun = r_sun - r_sat;
  const double body_distance = to_body.norm();
  const double sun_distance = to_sun.norm();
  if (!(body_distance > body_radius))
    throw NumericalError("shadow_geometry: satellite inside the occulting body");
  ShadowGeometry g;
  g.sun_apparent_radius = std::asin(sun_radius / sun_distance);
  g.body_apparent_radius = std::asin(body_radius / body_distance);
  // atan2 of |u×w| and u·w keeps full precision for small and large separations alike.
  g.separation = std::atan2(to_body.cross(to_sun).norm(), to_body.dot(to_sun));
  return g;
}

double shadow_fraction_conical(const Vec3d& r_sat, const Vec3d& r_sun,
                               const Vec3d& r_occulting_body, double body_radius,
                               double sun_radius) {
  const ShadowGeometry g = shadow_geometry(r_sat, r_sun, r_occulting_body, body_radius, sun_radius);
  const double a = g.sun_apparent_radius;
  const double b = g.body_apparent_radius;
  const double c = g.separation;
  if (c >= a + b) return 1.0;                    // no overlap of the disks
  if (c <= b - a) return 0.0;                    // umbra: Sun fully hidden
  if (c <= a - b) return 1.0 - b * b / (a * a);  // antumbra: body inside the solar disk
  // Partial overlap (M&G eq. 3.87): area of the lens shared by two circles of radii a and b whose
  // centres are c apart; x is the distance from the Sun's centre to the chord.
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(std::max(a * a - x * x, 0.0));
  const double area = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                      b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return std::clamp(1.0 - area / (constants::pi * a * a), 0.0, 1.0);
}

EclipseSwitching eclipse_switching_functions(const Vec3d& r_sat, const Vec3d& r_sun,
                                             const Vec3d& r_occulting_body, double body_radius,
                                             double sun_radius) {
  const ShadowGeometry g = shadow_geometry(r_sat, r_sun, r_occulting_body, body_radius, sun_radius);
  EclipseSwitching s;
  s.penumbra = g.separation - (g.sun_apparent_radius + g.body_apparent_radius);
  s.umbra = g.separation - (g.body_apparent_radius - g.sun_apparent_radius);
  return s;
}

}  // namespace sk
