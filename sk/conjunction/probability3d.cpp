#include "sk/conjunction/probability3d.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sk/conjunction/two_body.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::conjunction {
namespace {

using constants::pi;

// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n from the Chebyshev guess).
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

// Linearised two-body state-transition matrix over dt by central differences of the exact flow;
// steps of 1e-6 of the state scale give ~1e-10 relative accuracy, ample for a covariance.
Mat6d transition_matrix(const Vec6d& x0, double dt) {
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

constexpr double inv_sqrt_2pi = 0.39894228040143267794;

// E[(−X)⁺] for X ~ N(μ, σ²).
double expected_inflow(double mu, double sigma) {
  if (sigma <= 1e-14 * std::abs(mu)) return mu < 0.0 ? -mu : 0.0;
  const double z = mu / sigma;
  return sigma * inv_sqrt_2pi * std::exp(-0.5 * z * z) - mu * 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace

double pc_coppola_3d(const ObjectState& primary, const ObjectState& secondary,
                     double hard_body_radius, const Coppola3dOptions& options) {
  check_finite_all(primary.state, "primary state");
  check_finite_all(secondary.state, "secondary state");
  if (!(hard_body_radius > 0.0)) throw NumericalError("hard-body radius must be positive");
  std::vector<double> tx, tw, cx, cw;
  gauss_legendre(8, tx, tw);
  gauss_legendre(options.polar_nodes, cx, cw);
  const int na = options.azimuth_nodes;
  const double r2 = hard_body_radius * hard_body_radius;

  // The flux arrives over the crossing time of the position Gaussian conditioned on the cross-track
  // coordinates, σ_c/v with σ_c = 1/√(uᵀP⁻¹u), centred where the density along the line through
  // the sphere centre peaks, t_c = −uᵀP⁻¹m/(v·uᵀP⁻¹u). σ_c can be far shorter than the marginal σ
  // along u when the covariance is elongated obliquely, so the default window is t_c ± (8σ_c + 2R)/v
  // with at least one 8-node panel per min(σ_c, R)/v.
  const Vec3d m0 = primary.state.head<3>() - secondary.state.head<3>();
  const Vec3d v_rel = primary.state.tail<3>() - secondary.state.tail<3>();
  const double speed = v_rel.norm();
  const Vec3d u = v_rel / speed;
  const Mat3d c0 = primary.covariance.topLeftCorner<3, 3>() + secondary.covariance.topLeftCorner<3, 3>();
  const Eigen::LLT<Mat3d> c0_llt(c0);
  if (c0_llt.info() != Eigen::Success) throw NumericalError("3D probability: position covariance not positive definite");
  const double u_pinv_u = u.dot(c0_llt.solve(u));
  const double sigma_cond = 1.0 / std::sqrt(u_pinv_u);
  double t_lo, t_hi;
  if (options.window_s > 0.0) {
    t_lo = -options.window_s;
    t_hi = options.window_s;
  } else {
    const double cap = default_encounter_window(primary, secondary, hard_body_radius);
    const double t_c = std::clamp(-u.dot(c0_llt.solve(m0)) / (speed * u_pinv_u), -cap, cap);
    const double half = (8.0 * sigma_cond + 2.0 * hard_body_radius) / speed;
    t_lo = std::max(-cap, t_c - half);
    t_hi = std::min(cap, t_c + half);
  }
  const double needed = (t_hi - t_lo) * speed / std::min(sigma_cond, hard_body_radius);
  const int panels = static_cast<int>(std::min(20000.0, std::max<double>(options.time_panels, std::ceil(needed))));
  double total = 0.0;
  const double panel = (t_hi - t_lo) / panels;
  for (int k = 0; k < panels; ++k) {
    const double t0 = t_lo + k * panel;
    for (int q = 0; q < 8; ++q) {
      const double t = t0 + 0.5 * panel * (tx[q] + 1.0);
      const double wt = 0.5 * panel * tw[q];
      const Mat6d phi_p = transition_matrix(primary.state, t);
      const Mat6d phi_s = transition_matrix(secondary.state, t);
      const Vec6d m = propagate_two_body(primary.state, t) - propagate_two_body(secondary.state, t);
      const Mat6d p = phi_p * primary.covariance * phi_p.transpose() +
                      phi_s * secondary.covariance * phi_s.transpose();
      const Mat3d prr = p.topLeftCorner<3, 3>();
      const Eigen::LLT<Mat3d> llt(prr);
      if (llt.info() != Eigen::Success) throw NumericalError("3D probability: position covariance not positive definite");
      const Mat3d prr_inv = llt.solve(Mat3d::Identity());
      const Eigen::Matrix<double, 3, 3> gain = p.bottomLeftCorner<3, 3>() * prr_inv;  // P_vr P_rr⁻¹
      const Mat3d cond = p.bottomRightCorner<3, 3>() - gain * p.topRightCorner<3, 3>();
      const double norm = 1.0 / std::sqrt(std::pow(2.0 * pi, 3) * prr.determinant());
      const Vec3d mr = m.head<3>(), mv = m.tail<3>();
      // Sphere frame with its pole along the mean relative velocity, so that the kink of the
      // inflow at n̂·v = 0 (no velocity uncertainty) falls on the equator between the two
      // Gauss–Legendre hemispheres.
      const Vec3d e3 = mv.normalized();
      Vec3d e1 = e3.unitOrthogonal();
      const Vec3d e2 = e3.cross(e1);
      double rate = 0.0;
      for (int hemi = 0; hemi < 2; ++hemi) {
        for (int i = 0; i < options.polar_nodes; ++i) {
          const double c = 0.5 * (cx[i] + 1.0) * (hemi == 0 ? -1.0 : 1.0);  // cos θ
          const double wc = 0.5 * cw[i];
          const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
          for (int j = 0; j < na; ++j) {
            const double ph = 2.0 * pi * j / na;
            const Vec3d n = c * e3 + s * (std::cos(ph) * e1 + std::sin(ph) * e2);
            const Vec3d d = hard_body_radius * n - mr;
            const double density = norm * std::exp(-0.5 * d.dot(prr_inv * d));
            const Vec3d v_mean = mv + gain * d;
            const double mu = n.dot(v_mean);
            const double sigma = std::sqrt(std::max(0.0, n.dot(cond * n)));
            rate += wc * (2.0 * pi / na) * density * expected_inflow(mu, sigma);
          }
        }
      }
      total += wt * r2 * rate;
    }
  }
  return total;
}

}  // namespace sk::conjunction
