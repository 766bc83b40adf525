#include "sk/collocation/sensor_cones.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/optim/golden_section.hpp"

namespace sk::collocation {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double infinity = std::numeric_limits<double>::infinity();

void check_cone(const SensorCone& cone) {
  if (!cone.boresight.allFinite() || std::abs(cone.boresight.norm() - 1.0) > 1e-9)
    throw InputError("sensor cone: the boresight must be a unit vector");
  if (!(cone.half_angle > 0.0 && cone.half_angle < 0.5 * pi))
    throw InputError("sensor cone: the half-angle must lie in (0, 90) degrees");
}

// Is ρ inside the cone, with a relative slack that keeps the roots of the boundary inside?
double cone_margin(const Vec3d& rho, const SensorCone& cone) {
  return rho.dot(cone.boresight) - rho.norm() * std::cos(cone.half_angle);
}

// For the orbit point p (rational position at φ_L = 0), the violating shifts s along T are
// {s : (p + s t̂)·b̂ ≥ ‖p + s t̂‖ cos β}. The set is bounded by the roots of the squared condition
// A s² + B s + C = 0 and of the half-space (p + s t̂)·b̂ = 0, so its infimum over s ≥ 0 and
// supremum over s ≤ 0 are among {0} ∪ those roots.
void violating_shifts(const Vec3d& p, const SensorCone& cone, ConeOpenEnds& ends) {
  const Vec3d& b = cone.boresight;
  const double c2 = std::cos(cone.half_angle) * std::cos(cone.half_angle);
  const double pb = p.dot(b), bt = b(1), pt = p(1);
  const double A = bt * bt - c2;
  const double B = 2.0 * (pb * bt - c2 * pt);
  const double C = pb * pb - c2 * p.squaredNorm();
  double candidates[4];
  int n = 0;
  candidates[n++] = 0.0;
  if (std::abs(A) > 1e-15) {
    const double disc = B * B - 4.0 * A * C;
    if (disc >= 0.0) {
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      if (q != 0.0) candidates[n++] = C / q;
      candidates[n++] = q / A;
    }
  } else if (std::abs(B) > 1e-15) {
    candidates[n++] = -C / B;
  }
  if (std::abs(bt) > 1e-15) candidates[n++] = -pb / bt;
  const double scale = 1e-10 * (1.0 + p.norm());
  for (int k = 0; k < n; ++k) {
    const double s = candidates[k];
    if (!std::isfinite(s)) continue;
    const Vec3d rho = p + s * Vec3d::UnitY();
    if (cone_margin(rho, cone) < -scale) continue;
    if (s >= 0.0) ends.positive = std::min(ends.positive, s);
    if (s <= 0.0) ends.negative = std::max(ends.negative, s);
  }
}

Vec3d rational_position(double phi_a, double phi_i, double delta_omega, double mean_anomaly) {
  return {phi_a - std::cos(mean_anomaly), 2.0 * std::sin(mean_anomaly),
          phi_i * std::sin(mean_anomaly + delta_omega)};
}

}  // namespace

SensorCone earth_sensor_table_3_1() { return {Vec3d(-1.0, 0.0, 0.0), 9.0 * pi / 180.0}; }

SensorCone star_sensor_table_3_1() {
  return {Vec3d(0.0, std::cos(30.0 * pi / 180.0), std::sin(30.0 * pi / 180.0)), 26.0 * pi / 180.0};
}

bool orbit_plane_clears_cone(const RationalElements& r, const SensorCone& cone) {
  check_cone(cone);
  const Vec3d h = relative_orbit_normal(r);
  return std::abs(h.dot(cone.boresight)) >= h.norm() * std::sin(cone.half_angle);
}

ConeOpenEnds cone_open_ends(double phi_a, double phi_i, double delta_omega, const SensorCone& cone,
                            int anomaly_grid) {
  check_cone(cone);
  if (!std::isfinite(phi_a) || !std::isfinite(phi_i) || !std::isfinite(delta_omega))
    throw InputError("cone_open_ends: non-finite rational elements");
  if (anomaly_grid < 8 || anomaly_grid > 10000000)
    throw InputError("cone_open_ends: anomaly_grid must lie in [8, 1e7]");
  ConeOpenEnds ends{infinity, -infinity};
  // The open end as a function of δM is piecewise smooth; the grid's best cells are refined by
  // a golden-section search on the one-sided shift.
  const double step = 2.0 * pi / anomaly_grid;
  auto shifts_at = [&](double m) {
    ConeOpenEnds e{infinity, -infinity};
    violating_shifts(rational_position(phi_a, phi_i, delta_omega, m), cone, e);
    return e;
  };
  double best_pos_m = 0.0, best_neg_m = 0.0;
  for (int k = 0; k < anomaly_grid; ++k) {
    const double m = k * step;
    const ConeOpenEnds e = shifts_at(m);
    if (e.positive < ends.positive) ends.positive = e.positive, best_pos_m = m;
    if (e.negative > ends.negative) ends.negative = e.negative, best_neg_m = m;
  }
  auto refine = [&](double m0, auto&& value) {
    const optim::GoldenSectionMinimum g = optim::golden_section_minimum(value, m0 - step, m0 + step, 1e-12);
    return std::min(g.smallest_probe, value(g.x));
  };
  if (std::isfinite(ends.positive) && ends.positive > 0.0)
    ends.positive = std::min(ends.positive, refine(best_pos_m, [&](double m) { return shifts_at(m).positive; }));
  if (std::isfinite(ends.negative) && ends.negative < 0.0)
    ends.negative = std::max(ends.negative, -refine(best_neg_m, [&](double m) { return -shifts_at(m).negative; }));
  return ends;
}

ConeOpenEnds cone_open_ends(double phi_a_min, double phi_a_max, double phi_i, double delta_omega,
                            const SensorCone& cone, int phi_a_grid, int anomaly_grid) {
  if (!(phi_a_min <= phi_a_max) || !std::isfinite(phi_a_min) || !std::isfinite(phi_a_max))
    throw InputError("cone_open_ends: need a finite range phi_a_min <= phi_a_max");
  if (phi_a_grid < 1 || phi_a_grid > 100000) throw InputError("cone_open_ends: phi_a_grid must lie in [1, 1e5]");
  ConeOpenEnds ends{infinity, -infinity};
  for (int j = 0; j < phi_a_grid; ++j) {
    const double phi_a =
        phi_a_grid == 1 ? 0.5 * (phi_a_min + phi_a_max) : phi_a_min + (phi_a_max - phi_a_min) * j / (phi_a_grid - 1);
    const ConeOpenEnds e = cone_open_ends(phi_a, phi_i, delta_omega, cone, anomaly_grid);
    ends.positive = std::min(ends.positive, e.positive);
    ends.negative = std::max(ends.negative, e.negative);
  }
  return ends;
}

ConeOpenEnds cone_open_ends_over_windows(const CircularWindow& e_window, const CircularWindow& i_window,
                                         double phi_a_max, const SensorCone& cone, int boundary_grid,
                                         int anomaly_grid) {
  if (!(e_window.centre.norm() > e_window.radius) || !(i_window.centre.norm() > i_window.radius))
    throw InputError("cone_open_ends_over_windows: both windows must leave out the origin (Assumption 3.11)");
  if (!(phi_a_max >= 0.0) || !std::isfinite(phi_a_max))
    throw InputError("cone_open_ends_over_windows: phi_a_max must be finite and non-negative");
  if (boundary_grid < 4 || boundary_grid > 100000)
    throw InputError("cone_open_ends_over_windows: boundary_grid must lie in [4, 1e5]");
  // Every pair of points of the two circles (and their centres): the rational elements (3.58)–(3.59)
  // of each pair, its open ends in φ_L scaled back to ΔL = δe φ_L.
  std::vector<Vec2d> e_points{e_window.centre}, i_points{i_window.centre};
  for (int k = 0; k < boundary_grid; ++k) {
    const double t = 2.0 * pi * k / boundary_grid;
    e_points.push_back(e_window.centre + e_window.radius * Vec2d(std::cos(t), std::sin(t)));
    i_points.push_back(i_window.centre + i_window.radius * Vec2d(std::cos(t), std::sin(t)));
  }
  return cone_open_ends_over_points(e_points, i_points, phi_a_max, cone, anomaly_grid);
}

ConeOpenEnds cone_open_ends_over_points(const std::vector<Vec2d>& e_points, const std::vector<Vec2d>& i_points,
                                        double phi_a_max, const SensorCone& cone, int anomaly_grid) {
  if (!(phi_a_max >= 0.0) || !std::isfinite(phi_a_max))
    throw InputError("cone_open_ends_over_points: phi_a_max must be finite and non-negative");
  if (e_points.empty() || i_points.empty()) throw InputError("cone_open_ends_over_points: no points");
  for (const auto* set : {&e_points, &i_points})
    for (const Vec2d& p : *set)
      if (!p.allFinite() || !(p.norm() > 0.0))
        throw InputError("cone_open_ends_over_points: points must be finite and leave out the origin (Assumption 3.11)");
  ConeOpenEnds ends{infinity, -infinity};
  for (const Vec2d& de : e_points) {
    for (const Vec2d& di : i_points) {
      const double delta_e = de.norm();
      const double d_omega = std::atan2(de(1) * di(0) - de(0) * di(1), de(0) * di(0) + de(1) * di(1));  // (3.58)
      const double phi_i = di.norm() / delta_e;                                                          // (3.59)
      const ConeOpenEnds e = cone_open_ends(-phi_a_max, phi_a_max, phi_i, d_omega, cone, phi_a_max > 0.0 ? 3 : 1,
                                            anomaly_grid);
      ends.positive = std::min(ends.positive, delta_e * e.positive);
      ends.negative = std::max(ends.negative, delta_e * e.negative);
    }
  }
  return ends;
}

}  // namespace sk::collocation
