#include "sk/conjunction/probability2d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <vector>

#include "sk/conjunction/gauss_kronrod.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::conjunction {
namespace {

using constants::pi;
constexpr double sqrt2 = 1.41421356237309504880;

// Φ(b) − Φ(a) for a ≤ b without cancellation in the tails.
double normal_interval(double a, double b) {
  if (a > 0.0) return 0.5 * (std::erfc(a / sqrt2) - std::erfc(b / sqrt2));
  if (b < 0.0) return 0.5 * (std::erfc(-b / sqrt2) - std::erfc(-a / sqrt2));
  return 1.0 - 0.5 * std::erfc(b / sqrt2) - 0.5 * std::erfc(-a / sqrt2);
}

// Adaptive bisection of the panel with the largest error estimate until the total error is below
// rel_tol·|total| (the Gauss–Kronrod difference overestimates the error of the Kronrod value).
template <class F>
double integrate_adaptive(const F& f, const std::vector<double>& breaks, double rel_tol) {
  std::priority_queue<KronrodPanel> panels;
  double total = 0.0, error = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    KronrodPanel p = gauss_kronrod(f, breaks[i], breaks[i + 1]);
    total += p.value;
    error += p.error;
    panels.push(p);
  }
  int subdivisions = 0;
  while (error > rel_tol * std::abs(total) && error > 1e-300 && subdivisions < 4000) {
    const KronrodPanel worst = panels.top();
    panels.pop();
    const double mid = 0.5 * (worst.a + worst.b);
    const KronrodPanel left = gauss_kronrod(f, worst.a, mid);
    const KronrodPanel right = gauss_kronrod(f, mid, worst.b);
    total += left.value + right.value - worst.value;
    error += left.error + right.error - worst.error;
    panels.push(left);
    panels.push(right);
    ++subdivisions;
  }
  // Re-sum to remove the drift of the running updates.
  double sum = 0.0;
  while (!panels.empty()) {
    sum += panels.top().value;
    panels.pop();
  }
  return sum;
}

// Regularised lower incomplete gamma P(n, a) for integer n ≥ 1, a ≥ 0, accurate in both tails.
double lower_gamma_regularised(int n, double a) {
  if (a == 0.0) return 0.0;
  if (a < n + 1.0) {
    // Tail series e^{-a} Σ_{k ≥ n} a^k/k!, all terms positive.
    double term = std::exp(-a + n * std::log(a) - std::lgamma(n + 1.0));
    double sum = 0.0;
    for (int k = n; k < n + 2000; ++k) {
      sum += term;
      term *= a / (k + 1.0);
      if (term < 1e-17 * sum) break;
    }
    return sum;
  }
  // 1 − e^{-a} Σ_{k<n} a^k/k!, the subtracted sum being small.
  double term = std::exp(-a);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    sum += term;
    term *= a / (k + 1.0);
  }
  return 1.0 - sum;
}

void check_encounter(const PrincipalEncounter& p) {
  check_finite(p.x, "encounter miss");
  check_finite(p.y, "encounter miss");
  if (!(p.sigma_x > 0.0) || !(p.sigma_y > 0.0) || !std::isfinite(p.sigma_y)) {
    throw NumericalError("encounter-plane covariance is not positive definite");
  }
  if (!(p.hard_body_radius > 0.0) || !std::isfinite(p.hard_body_radius)) {
    throw NumericalError("hard-body radius must be positive and finite");
  }
}

}  // namespace

double pc_foster(const PrincipalEncounter& p, double rel_tol) {
  check_encounter(p);
  const double r = p.hard_body_radius;
  const double norm = 1.0 / (std::sqrt(2.0 * pi) * p.sigma_x);
  auto integrand = [&](double theta) {
    const double x = r * std::sin(theta);
    const double half_chord = r * std::cos(theta);
    const double dx = (x - p.x) / p.sigma_x;
    const double strip =
        normal_interval((-half_chord - p.y) / p.sigma_y, (half_chord - p.y) / p.sigma_y);
    return norm * std::exp(-0.5 * dx * dx) * strip * half_chord;  // dx/dθ = R cosθ = half chord
  };
  // Breakpoints where the integrand changes on a short scale: the Gaussian peak along x and the
  // chord length equal to |y| (where the strip probability switches on).
  std::vector<double> xs = {p.x - 4.0 * p.sigma_x, p.x, p.x + 4.0 * p.sigma_x};
  if (std::abs(p.y) < r) {
    const double c = std::sqrt(r * r - p.y * p.y);
    xs.push_back(-c);
    xs.push_back(c);
  }
  std::vector<double> breaks = {-0.5 * pi, 0.5 * pi};
  for (double x : xs) {
    if (x > -r && x < r) breaks.push_back(std::asin(x / r));
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  return integrate_adaptive(integrand, breaks, rel_tol);
}

double pc_foster(const Encounter2D& e, double rel_tol) {
  return pc_foster(principal_axes(e), rel_tol);
}

double pc_chan(double u, double v, int terms) {
  check_finite(u, "Chan u");
  check_finite(v, "Chan v");
  if (terms < 1) throw InputError("Chan series: the number of terms must be at least 1");
  if (u < 0.0 || v < 0.0) throw NumericalError("Chan series: u and v must be non-negative");
  const double a = 0.5 * u, b = 0.5 * v;
  double weight = std::exp(-b);  // e^{-b} b^m / m!
  double sum = 0.0;
  for (int m = 0; m < terms; ++m) {
    sum += weight * lower_gamma_regularised(m + 1, a);
    weight *= b / (m + 1.0);
  }
  return sum;
}

double chan_u(const Encounter2D& e) {
  const double det = e.covariance.determinant();
  if (!(det > 0.0)) throw NumericalError("encounter-plane covariance is not positive definite");
  return e.hard_body_radius * e.hard_body_radius / std::sqrt(det);
}

double pc_chan(const Encounter2D& e, int terms) {
  return pc_chan(chan_u(e), mahalanobis_sq(e), terms);
}

int alfano_2005_order(const PrincipalEncounter& p) {
  const double smallest = std::min({p.sigma_x, p.sigma_y, std::hypot(p.x, p.y)});
  const double m_real = smallest > 0.0 ? 5.0 * p.hard_body_radius / smallest : 1e300;
  return static_cast<int>(std::clamp(m_real, 10.0, 100000.0));
}

double pc_alfano_2005(const PrincipalEncounter& p) {
  return pc_alfano_series(p, alfano_2005_order(p));
}

double pc_alfano_series(const PrincipalEncounter& p, int m) {
  check_encounter(p);
  if (m < 1) throw InputError("Alfano series: the order must be at least 1");
  const double r = p.hard_body_radius;
  const double dx = r / (2.0 * m);
  const double sy = sqrt2 * p.sigma_y;
  const double two_var_x = 2.0 * p.sigma_x * p.sigma_x;
  // The integrand is folded onto x ∈ [−R, 0] (Gaussians at ±x_m); Simpson with 2m panels.
  auto folded = [&](double x) {
    const double c = std::sqrt(std::max(0.0, r * r - x * x));
    return (std::erf((c - p.y) / sy) - std::erf((-c - p.y) / sy)) *
           (std::exp(-(x - p.x) * (x - p.x) / two_var_x) +
            std::exp(-(x + p.x) * (x + p.x) / two_var_x));
  };
  // Alfano evaluates the first node slightly inside the disk edge (x₀ = −R + 0.015Δx), where
  // the exact value is zero but its derivative singular.
  const double m0 = 2.0 * folded(-r + 0.015 * dx);
  double even = 0.0;
  for (int i = 1; i < m; ++i) even += folded(2.0 * i * dx - r);
  // Centre node x = 0 counted once (half of the folded value, doubled by the Simpson weight 2).
  even += std::exp(-p.x * p.x / two_var_x) * (std::erf((r - p.y) / sy) - std::erf((-r - p.y) / sy));
  double odd = 0.0;
  for (int i = 1; i <= m; ++i) odd += folded((2.0 * i - 1.0) * dx - r);
  return dx / (3.0 * p.sigma_x * std::sqrt(8.0 * pi)) * (m0 + 2.0 * even + 4.0 * odd);
}

double pc_alfano_2005(const Encounter2D& e) { return pc_alfano_2005(principal_axes(e)); }

double pc_alfano_strips(const PrincipalEncounter& p, int strips) {
  check_encounter(p);
  if (strips < 2) throw InputError("Alfano strip series: at least 2 strips are needed");
  const double r = p.hard_body_radius;
  const double width = 2.0 * r / strips;
  double sum = 0.0;
  for (int i = 1; i < strips; ++i) {
    // Nodes from the integer i(n − i) so that the chord is exact at the symmetric nodes.
    const double y = r * (2.0 * i - strips) / strips;
    const double half_chord = width * std::sqrt(static_cast<double>(i) * (strips - i));
    const double dy = (y - p.y) / p.sigma_y;
    sum += std::exp(-0.5 * dy * dy) *
           normal_interval((-half_chord - p.x) / p.sigma_x, (half_chord - p.x) / p.sigma_x);
  }
  return width / (std::sqrt(2.0 * pi) * p.sigma_y) * sum;
}

double pc_alfano_strips(const Encounter2D& e, int strips) {
  return pc_alfano_strips(principal_axes(e), strips);
}

double pc_patera(const Encounter2D& e, double rel_tol) {
  const PrincipalEncounter p = principal_axes(e);
  check_encounter(p);
  const double r = p.hard_body_radius;
  // In coordinates where the Gaussian is standard, P = (1/2π)∮(1 − e^{-ρ²/2})dθ around the scaled
  // disk boundary when the mean is inside (∮dθ = 2π) and −(1/2π)∮e^{-ρ²/2}dθ when it is outside
  // (∮dθ = 0). Inside, the first is written −(1/2π)∮expm1(−ρ²/2)dθ to avoid 1 − (1 − ε)
  // cancellation; outside, the integrand must stay O(e^{-ρ²/2}) for tiny probabilities.
  const bool inside = p.x * p.x + p.y * p.y < r * r;
  auto integrand = [&](double s) {
    const double w1 = (r * std::cos(s) - p.x) / p.sigma_x;
    const double w2 = (r * std::sin(s) - p.y) / p.sigma_y;
    const double dw1 = -r * std::sin(s) / p.sigma_x;
    const double dw2 = r * std::cos(s) / p.sigma_y;
    const double rho2 = w1 * w1 + w2 * w2;
    const double weight = inside ? -std::expm1(-0.5 * rho2) : -std::exp(-0.5 * rho2);
    return weight * (w1 * dw2 - w2 * dw1) / rho2;
  };
  // Trapezoid rule on a periodic analytic integrand converges geometrically; refine by doubling,
  // reusing the previous nodes.
  int n = 64;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += integrand(2.0 * pi * i / n);
  double previous = sum / n;
  for (int level = 0; level < 14; ++level) {
    for (int i = 0; i < n; ++i) sum += integrand(2.0 * pi * (i + 0.5) / n);
    n *= 2;
    const double current = sum / n;
    if (std::abs(current - previous) <= rel_tol * std::abs(current)) return current;
    previous = current;
  }
  return previous;
}

double pc_alfriend_approx(const Encounter2D& e) {
  return 0.5 * chan_u(e) * std::exp(-0.5 * mahalanobis_sq(e));
}

double pc_max_alfriend(const Encounter2D& e) {
  const double v = mahalanobis_sq(e);
  if (!(v > 0.0)) throw NumericalError("maximum probability undefined for a zero miss distance");
  return chan_u(e) / (std::exp(1.0) * v);
}

ScaledMaximum pc_max_over_scaling(const Encounter2D& e) {
  auto pc_at = [&e](double log_k) {
    Encounter2D scaled = e;
    const double k = std::exp(log_k);
    scaled.covariance *= k * k;
    return pc_foster(scaled, 1e-10);
  };
  // Pc(k) is unimodal in k for a fixed miss vector: it vanishes for k → 0 (b outside the disk)
  // and decays as 1/k² for k → ∞. A zero miss inside the disk has its supremum at k → 0.
  double lo = std::log(1e-4), hi = std::log(1e4);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = pc_at(x1), f2 = pc_at(x2);
  for (int i = 0; i < 80 && hi - lo > 1e-9; ++i) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = pc_at(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = pc_at(x1);
    }
  }
  const double best = 0.5 * (lo + hi);
  return {pc_at(best), std::exp(best)};
}

double mahalanobis_sq_for_pc(double pc, double u, int terms) {
  check_finite(pc, "probability");
  if (!(pc > 0.0 && pc < 1.0)) throw InputError("poc2smd: the probability must lie in (0, 1)");
  const double at_zero = pc_chan(u, 0.0, terms);
  if (pc >= at_zero) {
    throw InputError("poc2smd: probability not reachable, it exceeds Chan's value at zero miss");
  }
  // Chan's series is decreasing in v; bracket then bisect to full double precision.
  double lo = 0.0, hi = 1.0;
  while (pc_chan(u, hi, terms) > pc) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e6) throw NumericalError("poc2smd: no bracket found");
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (pc_chan(u, mid, terms) > pc ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace sk::conjunction
