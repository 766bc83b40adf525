#include "sk/conjunction/two_body.hpp"

#include <cmath>

#include "sk/core/error.hpp"

namespace sk::conjunction {
namespace {

// Stumpff functions C(z) = (1 − cos√z)/z and S(z) = (√z − sin√z)/√z³, series near z = 0 where the
// closed forms cancel.
void stumpff(double z, double& c, double& s) {
  if (std::abs(z) < 0.1) {
    c = 1.0 / 2 - z * (1.0 / 24 - z * (1.0 / 720 - z * (1.0 / 40320 - z * (1.0 / 3628800 - z / 479001600.0))));
    s = 1.0 / 6 - z * (1.0 / 120 - z * (1.0 / 5040 - z * (1.0 / 362880 - z * (1.0 / 39916800 - z / 6227020800.0))));
  } else if (z > 0.0) {
    const double q = std::sqrt(z);
    c = (1.0 - std::cos(q)) / z;
    s = (q - std::sin(q)) / (q * z);
  } else {
    const double q = std::sqrt(-z);
    c = (std::cosh(q) - 1.0) / (-z);
    s = (std::sinh(q) - q) / (q * (-z));
  }
}

}  // namespace

Vec6d propagate_two_body(const Vec6d& state, double dt, double mu) {
  const Vec3d r0 = state.head<3>();
  const Vec3d v0 = state.tail<3>();
  if (dt == 0.0) return state;
  const double r0n = r0.norm();
  const double sqrt_mu = std::sqrt(mu);
  const double vr0 = r0.dot(v0) / r0n;
  const double alpha = 2.0 / r0n - v0.squaredNorm() / mu;  // 1/a
  // Initial guess: elliptic-orbit value, also good for the short arcs of an encounter.
  double chi = sqrt_mu * std::abs(alpha) * dt;
  if (alpha <= 0.0 || std::abs(chi) < 1e-300) chi = sqrt_mu * dt / r0n;
  double c = 0.5, s = 1.0 / 6.0;
  for (int iter = 0; iter < 60; ++iter) {
    const double z = alpha * chi * chi;
    stumpff(z, c, s);
    const double f = r0n * vr0 / sqrt_mu * chi * chi * c + (1.0 - alpha * r0n) * chi * chi * chi * s +
                     r0n * chi - sqrt_mu * dt;
    const double df = r0n * vr0 / sqrt_mu * chi * (1.0 - z * s) + (1.0 - alpha * r0n) * chi * chi * c + r0n;
    const double step = f / df;
    chi -= step;
    if (std::abs(step) <= 1e-14 * std::abs(chi)) break;
    if (iter == 59) throw NumericalError("two-body propagation: Kepler iteration did not converge");
  }
  const double z = alpha * chi * chi;
  stumpff(z, c, s);
  const double f = 1.0 - chi * chi / r0n * c;
  const double g = dt - chi * chi * chi * s / sqrt_mu;
  const Vec3d r = f * r0 + g * v0;
  const double rn = r.norm();
  const double fdot = sqrt_mu / (rn * r0n) * (alpha * chi * chi * chi * s - chi);
  const double gdot = 1.0 - chi * chi / rn * c;
  Vec6d out;
  out.head<3>() = r;
  out.tail<3>() = fdot * r0 + gdot * v0;
  return out;
}

TwoBodyFlow::TwoBodyFlow(const Vec6d& state, double mu)
    : r0_(state.head<3>()), v0_(state.tail<3>()), mu_(mu) {
  r0n_ = r0_.norm();
  sqrt_mu_ = std::sqrt(mu_);
  vr0_ = r0_.dot(v0_) / r0n_;
  alpha_ = 2.0 / r0n_ - v0_.squaredNorm() / mu_;
}

Vec6d TwoBodyFlow::at(double dt) {
  if (dt == 0.0) {
    Vec6d out;
    out << r0_, v0_;
    return out;
  }
  double chi;
  if (has_last_) {
    chi = last_chi_ + sqrt_mu_ * (dt - last_dt_) / last_r_;
  } else {
    chi = sqrt_mu_ * std::abs(alpha_) * dt;
    if (alpha_ <= 0.0 || std::abs(chi) < 1e-300) chi = sqrt_mu_ * dt / r0n_;
  }
  // The Stumpff values of the last iterate are kept: its step is below 1e-14·χ, which moves C and S
  // by a relative 1e-14·z (below 1e-13 m at GEO).
  double c = 0.5, s = 1.0 / 6.0;
  for (int iter = 0; iter < 60; ++iter) {
    const double z = alpha_ * chi * chi;
    stumpff(z, c, s);
    const double f = r0n_ * vr0_ / sqrt_mu_ * chi * chi * c + (1.0 - alpha_ * r0n_) * chi * chi * chi * s +
                     r0n_ * chi - sqrt_mu_ * dt;
    const double df = r0n_ * vr0_ / sqrt_mu_ * chi * (1.0 - z * s) + (1.0 - alpha_ * r0n_) * chi * chi * c + r0n_;
    const double step = f / df;
    chi -= step;
    if (std::abs(step) <= 1e-14 * std::abs(chi)) break;
    if (iter == 59) throw NumericalError("two-body propagation: Kepler iteration did not converge");
  }
  const double f = 1.0 - chi * chi / r0n_ * c;
  const double g = dt - chi * chi * chi * s / sqrt_mu_;
  const Vec3d r = f * r0_ + g * v0_;
  const double rn = r.norm();
  const double fdot = sqrt_mu_ / (rn * r0n_) * (alpha_ * chi * chi * chi * s - chi);
  const double gdot = 1.0 - chi * chi / rn * c;
  has_last_ = true;
  last_dt_ = dt;
  last_chi_ = chi;
  last_r_ = rn;
  Vec6d out;
  out.head<3>() = r;
  out.tail<3>() = fdot * r0_ + gdot * v0_;
  return out;
}

}  // namespace sk::conjunction
