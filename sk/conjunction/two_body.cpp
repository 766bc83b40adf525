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

}  // namespace sk::conjunction
