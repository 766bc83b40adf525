#include "sk/conjunction/probability_hall3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "sk/conjunction/collision_rate.hpp"
#include "sk/conjunction/gauss_kronrod.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::conjunction {
namespace {

// erfc⁻¹(γ) for 0 < γ < 1 by Newton on erfc (monotone, convex for x > 0).
double inverse_erfc(double gamma) {
  double x = gamma < 1.0 ? std::sqrt(-std::log(gamma)) : 0.0;
  for (int i = 0; i < 60; ++i) {
    const double f = std::erfc(x) - gamma;
    const double df = -2.0 / std::sqrt(constants::pi) * std::exp(-x * x);
    const double step = f / df;
    x -= step;
    if (std::abs(step) < 1e-14 * std::max(1.0, std::abs(x))) break;
  }
  return x;
}

// Ṅc on [a, b] by globally adaptive Gauss–Kronrod 7/15; `budget` counts rate evaluations left.
struct SpanIntegral {
  double value = 0.0;
  double max_rate = 0.0;
  bool converged = true;
};

template <class Rate>
SpanIntegral integrate_rate(const Rate& rate, double a, double b, int initial_panels, double rel_tol,
                            double abs_floor, int& budget) {
  SpanIntegral out;
  auto f = [&](double t) {
    const double r = rate(t);
    out.max_rate = std::max(out.max_rate, r);
    --budget;
    return r;
  };
  std::priority_queue<KronrodPanel> panels;
  double total = 0.0, error = 0.0;
  for (int i = 0; i < initial_panels; ++i) {
    const KronrodPanel p = gauss_kronrod(f, a + (b - a) * i / initial_panels, a + (b - a) * (i + 1) / initial_panels);
    total += p.value;
    error += p.error;
    panels.push(p);
  }
  while (error > std::max(rel_tol * std::abs(total), abs_floor) && error > 1e-300) {
    if (budget < 30) {
      out.converged = false;
      break;
    }
    const KronrodPanel worst = panels.top();
    panels.pop();
    const double mid = 0.5 * (worst.a + worst.b);
    const KronrodPanel left = gauss_kronrod(f, worst.a, mid);
    const KronrodPanel right = gauss_kronrod(f, mid, worst.b);
    total += left.value + right.value - worst.value;
    error += left.error + right.error - worst.error;
    panels.push(left);
    panels.push(right);
  }
  while (!panels.empty()) {
    out.value += panels.top().value;
    panels.pop();
  }
  return out;
}

}  // namespace

double orbital_period(const Vec6d& state) {
  const double inv_a = 2.0 / state.head<3>().norm() - state.tail<3>().squaredNorm() / constants::gm_earth;
  if (!(inv_a > 0.0)) return std::numeric_limits<double>::infinity();
  return constants::two_pi * std::sqrt(1.0 / (inv_a * inv_a * inv_a) / constants::gm_earth);
}

std::pair<double, double> linear_conjunction_bounds(const ObjectState& primary, const ObjectState& secondary,
                                                    double hard_body_radius, double gamma) {
  const Vec3d r = primary.state.head<3>() - secondary.state.head<3>();
  const Vec3d v = primary.state.tail<3>() - secondary.state.tail<3>();
  const double speed = v.norm();
  if (!(speed > 0.0)) throw NumericalError("conjunction bounds: zero relative velocity");
  // Encounter axes: x̂ along v, ŷ, ẑ across it.
  const Vec3d x = v / speed;
  const Vec3d y = x.unitOrthogonal();
  const Vec3d z = x.cross(y);
  Mat3d rot;
  rot.row(0) = x.transpose();
  rot.row(1) = y.transpose();
  rot.row(2) = z.transpose();
  const Mat3d a = rot * (primary.covariance.topLeftCorner<3, 3>() + secondary.covariance.topLeftCorner<3, 3>()) *
                  rot.transpose();
  const Vec3d re = rot * r;
  const double eta2 = a(0, 0);
  const Eigen::Vector2d w = a.block<2, 1>(1, 0);
  const Eigen::Matrix2d across = a.block<2, 2>(1, 1);
  const Eigen::LLT<Eigen::Matrix2d> llt(across);
  if (llt.info() != Eigen::Success) throw NumericalError("conjunction bounds: cross-track covariance not positive definite");
  // Conditional mean of the along-track coordinate: x̄ + bᵀ(yz − ȳz), b = A_yz⁻¹ w; variance η² − bᵀw.
  const Eigen::Vector2d b = llt.solve(w);
  const double sigma_c = std::sqrt(std::max(0.0, eta2 - b.dot(w)));
  const double spread = inverse_erfc(gamma) * std::sqrt(2.0) * sigma_c;
  const double tilt = hard_body_radius * b.norm();  // bᵀ(yz) over the disk |yz| ≤ R
  // A sample of along-track coordinate ξ reaches its closest approach at t = −ξ/|v|; the sphere
  // adds its own half-length ±R along x̂.
  const double centre = re(0) - b.dot(re.tail<2>());
  const double lo = -(centre + tilt + spread + hard_body_radius) / speed;
  const double hi = -(centre - tilt - spread - hard_body_radius) / speed;
  return {lo, hi};
}

Hall3dResult pc_hall_3d(const ObjectState& primary, const ObjectState& secondary, double hard_body_radius,
                        const Hall3dOptions& options) {
  check_finite_all(primary.state, "primary state");
  check_finite_all(secondary.state, "secondary state");
  check_finite_all(primary.covariance, "primary covariance");
  check_finite_all(secondary.covariance, "secondary covariance");
  if (!(hard_body_radius > 0.0)) throw NumericalError("hard-body radius must be positive");
  Hall3dResult out;
  out.orbital_period_s = std::min(orbital_period(primary.state), orbital_period(secondary.state));
  if (!std::isfinite(out.orbital_period_s)) throw NumericalError("Hall 3D: an object is not on a bound orbit");
  const auto [c0, c1] = linear_conjunction_bounds(primary, secondary, hard_body_radius, options.gamma);
  out.coppola_start_s = c0;
  out.coppola_end_s = c1;

  const SphereRule rule = make_sphere_rule(options.polar_nodes, options.azimuth_nodes);
  auto rate = [&](double t) { return collision_rate(primary, secondary, hard_body_radius, t, rule); };
  int budget = options.max_rate_evaluations;
  const double half_period = 0.5 * out.orbital_period_s;

  // Intervals to integrate: the explicit span, or the linear bounds joined with every cell of a
  // scan of one orbital period (P/scan_cells steps) where the rate exceeds tail_tolerance × the
  // largest rate seen, widened by one cell on each side. Slow encounters have several humps
  // (Alfano 2009 case 1: at TCA and again ~10⁴ s later, as the curved relative paths return).
  std::vector<std::pair<double, double>> intervals;
  if (options.span_s) {
    intervals.push_back(*options.span_s);
  } else {
    const double lo = std::max(c0, -half_period), hi = std::min(c1, half_period);
    const int cells = options.scan_cells;
    const double h = out.orbital_period_s / cells;
    std::vector<double> t(cells + 1), r(cells + 1);
    double peak = 0.0;
    for (int i = 0; i <= cells; ++i) {
      t[i] = -half_period + h * i;
      r[i] = rate(t[i]);
      --budget;
      peak = std::max(peak, r[i]);
    }
    // The peak inside the linear bounds (a fast encounter's peak is narrower than the scan step).
    for (int i = 0; i <= 16; ++i) peak = std::max(peak, rate(lo + (hi - lo) * i / 16.0));
    budget -= 17;
    for (int i = 0; i < cells; ++i) {
      if (std::max(r[i], r[i + 1]) > options.tail_tolerance * peak) {
        intervals.emplace_back(std::max(-half_period, t[i] - h), std::min(half_period, t[i + 1] + h));
        if (i == 0 || i + 1 == cells) out.span_limited_by_period = true;
      }
    }
    std::sort(intervals.begin(), intervals.end());
    std::vector<std::pair<double, double>> merged;
    for (const auto& iv : intervals) {
      if (!merged.empty() && iv.first <= merged.back().second) {
        merged.back().second = std::max(merged.back().second, iv.second);
      } else {
        merged.push_back(iv);
      }
    }
    // The linear bounds are integrated as their own interval (a fast encounter's peak is far
    // narrower than a scan cell and must get the first panels); the scan cells outside them after.
    intervals.assign(1, {lo, hi});
    for (const auto& [a, b] : merged) {
      if (a < lo) intervals.emplace_back(a, std::min(b, lo));
      if (b > hi) intervals.emplace_back(std::max(a, hi), b);
    }
  }
  double nc = 0.0;
  bool converged = true;
  const double step = out.orbital_period_s / options.scan_cells;
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    const auto [a, b] = intervals[k];
    const int panels = k == 0 ? 8 : std::clamp(static_cast<int>(std::ceil(2.0 * (b - a) / step)), 2, 400);
    const SpanIntegral piece = integrate_rate(rate, a, b, panels, options.rel_tolerance, 0.0, budget);
    nc += piece.value;
    converged = converged && piece.converged;
  }
  double lo = intervals.front().first, hi = intervals.front().second;
  for (const auto& iv : intervals) {
    lo = std::min(lo, iv.first);
    hi = std::max(hi, iv.second);
  }
  out.start_s = lo;
  out.end_s = hi;
  out.nc = std::max(0.0, nc);
  out.pc = out.nc;
  out.pc_poisson = -std::expm1(-out.nc);
  out.converged = converged && budget >= 0;
  out.rate_evaluations = options.max_rate_evaluations - budget;
  return out;
}

}  // namespace sk::conjunction
