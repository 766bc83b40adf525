#include "sk/conjunction/collision_rate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sk/conjunction/gauss_kronrod.hpp"
#include "sk/conjunction/two_body.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::conjunction {
namespace {

using constants::pi;
constexpr double inv_sqrt_2pi = 0.39894228040143267794;

// E[(−X)⁺] for X ~ N(μ, σ²). Beyond |z| = 38 both exp(−z²/2) and erfc(|z|/√2) are below 1e-313
// (subnormal): the limits are returned at once instead of through libm's slow underflow path.
double expected_inflow(double mu, double sigma) {
  if (sigma <= 1e-14 * std::abs(mu)) return mu < 0.0 ? -mu : 0.0;
  const double z = mu / sigma;
  if (z > 38.0) return 0.0;
  if (z < -38.0) return -mu;
  return sigma * inv_sqrt_2pi * std::exp(-0.5 * z * z) - mu * 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace

void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

SphereRule make_sphere_rule(int polar_nodes, int azimuth_nodes) {
  SphereRule r;
  r.polar_nodes = polar_nodes;
  r.azimuth_nodes = azimuth_nodes;
  std::vector<double> x, w;
  gauss_legendre(polar_nodes, x, w);
  for (int hemi = 0; hemi < 2; ++hemi) {
    for (int i = 0; i < polar_nodes; ++i) {
      r.cos_theta.push_back(0.5 * (x[i] + 1.0) * (hemi == 0 ? -1.0 : 1.0));
      r.weight.push_back(0.5 * w[i] * 2.0 * pi / azimuth_nodes);
    }
  }
  for (int j = 0; j < azimuth_nodes; ++j) {
    const double ph = 2.0 * pi * j / azimuth_nodes;
    r.cos_phi.push_back(std::cos(ph));
    r.sin_phi.push_back(std::sin(ph));
  }
  return r;
}

// Steps of 1e-6 of the state scale give ~1e-10 relative accuracy, ample for a covariance.
Mat6d two_body_transition_matrix(const Vec6d& x0, double dt) {
  Mat6d phi;
  const double hr = 1e-6 * x0.head<3>().norm();
  const double hv = 1e-6 * x0.tail<3>().norm();
  for (int j = 0; j < 6; ++j) {
    const double h = j < 3 ? hr : hv;
    Vec6d plus = x0, minus = x0;
    plus(j) += h;
    minus(j) -= h;
    phi.col(j) = (propagate_two_body(plus, dt) - propagate_two_body(minus, dt)) / (2.0 * h);
  }
  return phi;
}

RelativeGaussian relative_gaussian_at(const ObjectState& primary, const ObjectState& secondary, double t) {
  RelativeGaussian g;
  if (t == 0.0) {
    g.mean = primary.state - secondary.state;
    g.covariance = primary.covariance + secondary.covariance;
    return g;
  }
  const Mat6d phi_p = two_body_transition_matrix(primary.state, t);
  const Mat6d phi_s = two_body_transition_matrix(secondary.state, t);
  g.mean = propagate_two_body(primary.state, t) - propagate_two_body(secondary.state, t);
  g.covariance = phi_p * primary.covariance * phi_p.transpose() + phi_s * secondary.covariance * phi_s.transpose();
  return g;
}

namespace {

// The integrand of the sphere integral, the inflow density R²·f_r(Rn̂)·E[(−n̂·v)⁺ | r = Rn̂] per
// steradian, for the relative Gaussian at one time.
struct SphereIntegrand {
  Mat3d prr_inv, gain, cond;
  Vec3d mr, mv;
  double norm = 0.0, radius = 0.0;

  SphereIntegrand(const RelativeGaussian& g, double hard_body_radius) : radius(hard_body_radius) {
    const Mat3d prr = 0.5 * (g.covariance.topLeftCorner<3, 3>() + g.covariance.topLeftCorner<3, 3>().transpose());
    const Eigen::LLT<Mat3d> llt(prr);
    if (llt.info() != Eigen::Success) {
      throw NumericalError("collision rate: propagated position covariance not positive definite");
    }
    prr_inv = llt.solve(Mat3d::Identity());
    gain = g.covariance.bottomLeftCorner<3, 3>() * prr_inv;  // P_vr P_rr⁻¹
    cond = g.covariance.bottomRightCorner<3, 3>() - gain * g.covariance.topRightCorner<3, 3>();
    const Mat3d l = llt.matrixL();
    const double det = std::pow(l(0, 0) * l(1, 1) * l(2, 2), 2);
    norm = 1.0 / std::sqrt(std::pow(2.0 * pi, 3) * det);
    mr = g.mean.head<3>();
    mv = g.mean.tail<3>();
  }
  double mahalanobis(const Vec3d& n) const {
    const Vec3d d = radius * n - mr;
    return d.dot(prr_inv * d);
  }
  double operator()(const Vec3d& n) const {
    const Vec3d d = radius * n - mr;
    const double q = d.dot(prr_inv * d);
    if (q > 1400.0) return 0.0;  // exp(−700): below every representable contribution
    const double mu = n.dot(mv + gain * d);
    const double sigma = std::sqrt(std::max(0.0, n.dot(cond * n)));
    return radius * radius * norm * std::exp(-0.5 * q) * expected_inflow(mu, sigma);
  }
};

// Fixed rule, pole along the mean relative velocity: for covariances wide compared with the sphere.
double sphere_fixed(const SphereIntegrand& f, const SphereRule& rule) {
  const Vec3d e3 = f.mv.norm() > 0.0 ? Vec3d(f.mv.normalized()) : Vec3d::UnitZ();
  const Vec3d e1 = e3.unitOrthogonal();
  const Vec3d e2 = e3.cross(e1);
  const int na = rule.azimuth_nodes;
  double rate = 0.0;
  for (std::size_t i = 0; i < rule.cos_theta.size(); ++i) {
    const double c = rule.cos_theta[i];
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const Vec3d axial = c * e3, e1s = s * e1, e2s = s * e2;
    double ring = 0.0;
    for (int j = 0; j < na; ++j) ring += f(axial + (rule.cos_phi[j] * e1s + rule.sin_phi[j] * e2s));
    rate += rule.weight[i] * ring;
  }
  return rate;
}

// Recursive adaptive Gauss–Kronrod 7/15 to an absolute tolerance.
template <class F>
double adapt(const F& f, double a, double b, double tol, int depth, long& evaluations) {
  const KronrodPanel p = gauss_kronrod(f, a, b);
  evaluations += 15;
  if (p.error <= tol || depth >= 24 || evaluations > 4'000'000) return p.value;
  const double m = 0.5 * (a + b);
  return adapt(f, a, m, 0.5 * tol, depth + 1, evaluations) + adapt(f, m, b, 0.5 * tol, depth + 1, evaluations);
}

template <class F>
double adapt_breaks(const F& f, std::vector<double> breaks, double tol, long& evaluations) {
  std::sort(breaks.begin(), breaks.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    if (breaks[i + 1] > breaks[i]) sum += adapt(f, breaks[i], breaks[i + 1], tol / breaks.size(), 0, evaluations);
  }
  return sum;
}

// Nested adaptive rule for a position covariance narrow compared with the sphere (σ_min < R/2):
// the density on the sphere is then a patch or band of angular width ~σ_min/R that a fixed rule
// misses. Pole along the covariance's narrowest axis (a band is then a ring u = const), break
// points at the sphere's point of highest density n* (found from the fixed rule's nodes and
// refined by projected gradient steps), absolute tolerance rel_tol × the integrand there × the
// patch's angular area.
double sphere_adaptive(const SphereIntegrand& f, const Mat3d& prr, double rel_tol) {
  Eigen::SelfAdjointEigenSolver<Mat3d> eig(prr);
  const double sigma_min = std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
  const Vec3d e3 = eig.eigenvectors().col(0);
  const Vec3d e1 = eig.eigenvectors().col(2);
  const Vec3d e2 = e3.cross(e1);
  // n*: best of a coarse grid, then projected gradient descent on the Mahalanobis distance.
  Vec3d best = Vec3d::UnitX();
  double q_best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 24; ++i) {
    const double u = -1.0 + (i + 0.5) / 12.0;
    for (int j = 0; j < 48; ++j) {
      const double ph = 2.0 * pi * j / 48.0;
      const double s = std::sqrt(1.0 - u * u);
      const Vec3d n = u * e3 + s * (std::cos(ph) * e1 + std::sin(ph) * e2);
      const double q = f.mahalanobis(n);
      if (q < q_best) {
        q_best = q;
        best = n;
      }
    }
  }
  double step = 0.05;
  for (int it = 0; it < 200 && step > 1e-12; ++it) {
    Vec3d grad = f.radius * (f.prr_inv * (f.radius * best - f.mr));
    grad -= grad.dot(best) * best;  // tangent part
    if (grad.norm() == 0.0) break;
    const Vec3d trial = (best - step * grad.normalized()).normalized();
    const double q = f.mahalanobis(trial);
    if (q < q_best) {
      q_best = q;
      best = trial;
      step *= 1.5;
    } else {
      step *= 0.5;
    }
  }
  const double u_star = std::clamp(best.dot(e3), -1.0, 1.0);
  const double phi_star = std::atan2(best.dot(e2), best.dot(e1));
  const double width = std::min(1.0, 3.0 * sigma_min / f.radius);
  // Scale of the integrand: the density at n* times a bound of the inflow speed there (the inflow
  // itself can vanish at n*, on the exit side of the sphere).
  if (q_best > 1400.0) return 0.0;
  const Vec3d d_best = f.radius * best - f.mr;
  const double speed_scale = (f.mv + f.gain * d_best).norm() + std::sqrt(std::max(0.0, f.cond.trace()));
  const double g_star = f.radius * f.radius * f.norm * std::exp(-0.5 * q_best) * speed_scale;
  if (!(g_star > 0.0)) return 0.0;
  // The patch integral is ~g*·width² and each ring integral ~g*·width.
  const double ring_tol = rel_tol * g_star * width;
  long evaluations = 0;
  auto ring = [&](double u) {
    const double s = std::sqrt(std::max(0.0, 1.0 - u * u));
    auto along = [&](double ph) { return f(u * e3 + s * (std::cos(ph) * e1 + std::sin(ph) * e2)); };
    return adapt_breaks(along, {phi_star - pi, phi_star - width, phi_star, phi_star + width, phi_star + pi},
                        ring_tol, evaluations);
  };
  const double v = adapt_breaks(ring, {-1.0, std::max(-1.0, u_star - width), u_star, std::min(1.0, u_star + width), 1.0},
                      rel_tol * g_star * width * width, evaluations);
  return v;
}

}  // namespace

double collision_rate(const RelativeGaussian& g, double hard_body_radius, const SphereRule& rule) {
  const SphereIntegrand f(g, hard_body_radius);
  const Mat3d prr = g.covariance.topLeftCorner<3, 3>();
  const double smallest = Eigen::SelfAdjointEigenSolver<Mat3d>(prr, Eigen::EigenvaluesOnly).eigenvalues()(0);
  if (std::sqrt(std::max(smallest, 0.0)) >= 0.5 * hard_body_radius) return sphere_fixed(f, rule);
  return sphere_adaptive(f, prr, 1e-6);
}

double collision_rate(const ObjectState& primary, const ObjectState& secondary, double hard_body_radius,
                      double t, const SphereRule& rule) {
  return collision_rate(relative_gaussian_at(primary, secondary, t), hard_body_radius, rule);
}

}  // namespace sk::conjunction
