#include "sk/leo/glare.hpp"

#include <algorithm>
#include <cmath>

#include "sk/core/error.hpp"
#include "sk/leo/circular_elements.hpp"
#include "sk/leo/slots.hpp"

namespace sk::leo {

Vec3d sun_direction_rtn(const Vec6d& state, const Vec3d& sun_position) {
  const Vec3d r = state.head<3>(), v = state.tail<3>();
  const Vec3d t = v.normalized(), n = r.cross(v).normalized(), rho = t.cross(n);
  const Vec3d s = (sun_position - r).normalized();
  return {s.dot(rho), s.dot(t), s.dot(n)};
}

GlareAngles glare_angles(const Vec3d& s) {
  GlareAngles g;
  g.b = std::acos(std::clamp(s.z(), -1.0, 1.0));
  g.beta = std::atan2(std::abs(s.x()), s.y());
  return g;
}

double glare_distance(double gamma, double b, double beta) {
  return std::acos(std::clamp(std::cos(gamma) * std::cos(b) + std::sin(gamma) * std::sin(b) * std::cos(beta), -1.0, 1.0));
}

double glare_closest_tilt(double b, double beta) { return std::atan2(std::sin(b) * std::cos(beta), std::cos(b)); }

GlareInterval glare_forbidden_interval(double b, double beta, double limit) {
  if (!std::isfinite(b) || !std::isfinite(beta) || !std::isfinite(limit))
    throw InputError("glare cone: non-finite angle");
  if (!(limit > 0.0 && limit < 0.5 * constants::pi))
    throw InputError("glare cone: the admissible angle plus margin must lie in (0, 90) deg");
  GlareInterval out;
  const double centre = glare_closest_tilt(b, beta);
  auto fun = [&](double u) { return glare_distance(centre + u, b, beta) - limit; };
  // fun(0) is the least distance; fun(π/2) = 90° − δ_lim > 0 (cos δ_dist = R cos u vanishes there).
  if (fun(0.0) >= 0.0) return out;
  double lo = 0.0, hi = 0.5 * constants::pi, u = hi;
  for (int k = 0; k < 100; ++k) {
    out.newton_iterations = k + 1;
    const double f = fun(u);
    if (f > 0.0) hi = u; else lo = u;
    // dδ/dγ = (sin γ cos b − cos γ sin b cos β)/sin δ.
    const double g = centre + u, d = glare_distance(g, b, beta);
    const double slope = (std::sin(g) * std::cos(b) - std::cos(g) * std::sin(b) * std::cos(beta)) / std::sin(d);
    double next = u - f / slope;
    if (!std::isfinite(next) || next <= lo || next >= hi) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - u) < 1e-13 || hi - lo < 1e-13;
    u = next;
    if (done) break;
  }
  out.exists = true;
  out.lower = centre - u;
  out.upper = centre + u;
  return out;
}

namespace {

// How far a ray from `start` turning in `direction` (±1) goes before it enters the open interval
// (centre − w, centre + w) modulo 2π: 0 when it starts inside.
double distance_to_interval(double start, double direction, double centre, double w) {
  if (std::abs(wrap_pi(start - centre)) < w) return 0.0;
  return std::max(0.0, wrap_two_pi(direction * (centre - start)) - w);
}

}  // namespace

MixedTilts mixed_tilts(const Vec3d& sun_rtn, bool eclipse, double gamma_max, const GlareCone& cone) {
  if (!(gamma_max >= 0.0 && gamma_max <= max_mixed_tilt)) throw InputError("glare cone: γ_max must lie in [0, 45] deg");
  if (!sun_rtn.allFinite() || std::abs(sun_rtn.norm() - 1.0) > 1e-9)
    throw InputError("glare cone: the Sun direction must be a finite unit vector");
  MixedTilts m{gamma_max, gamma_max};
  if (eclipse) return m;
  const GlareAngles a = glare_angles(sun_rtn);
  const GlareInterval iv = glare_forbidden_interval(a.b, a.beta, cone.limit());
  if (!iv.exists) return m;
  const double centre = 0.5 * (iv.lower + iv.upper), w = 0.5 * (iv.upper - iv.lower);
  m.plus = std::min(gamma_max, distance_to_interval(0.0, +1.0, centre, w));
  m.minus = std::min(gamma_max, distance_to_interval(constants::pi, -1.0, centre, w));
  return m;
}

}  // namespace sk::leo
