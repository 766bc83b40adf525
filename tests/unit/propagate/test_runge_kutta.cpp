// RK4 and RKF7(8): the Butcher tableau against the order conditions, two-body propagation against
// Kepler's solution (solved independently here), and the measured convergence order at fixed step.
#include <gtest/gtest.h>

#include <cmath>

#include "sk/core/types.hpp"
#include "sk/propagate/runge_kutta.hpp"

namespace {

using sk::Vec3d;
using sk::Vec6d;
constexpr double mu = 3.986004415e14;

Vec6d two_body(double /*t*/, const Vec6d& y) {
  const Vec3d r = y.head<3>();
  Vec6d d;
  d.head<3>() = y.tail<3>();
  d.tail<3>() = -mu / std::pow(r.norm(), 3) * r;
  return d;
}

// Kepler's solution for an orbit in the x–y plane rotated by inclination i about x, periapsis on
// the x axis at t = 0: Newton on E − e sin E = M.
Vec6d kepler_state(double a, double e, double inc, double t) {
  const double n = std::sqrt(mu / (a * a * a));
  const double M = n * t;
  double E = M;
  for (int k = 0; k < 50; ++k) {
    const double dE = (E - e * std::sin(E) - M) / (1.0 - e * std::cos(E));
    E -= dE;
    if (std::abs(dE) < 1e-15) break;
  }
  const double b = a * std::sqrt(1.0 - e * e);
  const double Edot = n / (1.0 - e * std::cos(E));
  const Vec3d r_pf(a * (std::cos(E) - e), b * std::sin(E), 0.0);
  const Vec3d v_pf(-a * std::sin(E) * Edot, b * std::cos(E) * Edot, 0.0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(inc, Vec3d::UnitX()).toRotationMatrix();
  Vec6d s;
  s << R * r_pf, R * v_pf;
  return s;
}

TEST(Rkf78Tableau, SatisfiesTheOrderConditionsOfTheQuadrature) {
  // Truth: a Runge–Kutta method of order p integrates t^k exactly for k < p, i.e.
  // Σ b_i c_i^k = 1/(k+1); and the row sums of a must equal c (consistency). Exact rationals, so
  // only rounding (1e-14) is allowed.
  using Tab = sk::propagate::Rkf78Tableau;
  for (int i = 0; i < Tab::stages; ++i) {
    double row = 0.0;
    for (int j = 0; j < i; ++j) row += Tab::a[i][j];
    EXPECT_NEAR(row, Tab::c[i], 1e-14) << "row " << i;
  }
  for (int k = 0; k < 8; ++k) {
    double s8 = 0.0, s7 = 0.0;
    for (int i = 0; i < Tab::stages; ++i) {
      s8 += Tab::b8[i] * std::pow(Tab::c[i], k);
      s7 += Tab::b7[i] * std::pow(Tab::c[i], k);
    }
    EXPECT_NEAR(s8, 1.0 / (k + 1), 1e-14) << "b8, k=" << k;
    if (k < 7) {
      EXPECT_NEAR(s7, 1.0 / (k + 1), 1e-14) << "b7, k=" << k;
    }
  }
}

TEST(TwoBody, Rkf78MatchesKeplerOver100Orbits) {
  const double a = 7000e3, e = 0.1, inc = 0.9;
  const double period = 2.0 * M_PI * std::sqrt(a * a * a / mu);
  sk::propagate::AdaptiveSettings s;
  s.abs_tol = 1e-9;
  s.rel_tol = 1e-14;
  sk::propagate::Rkf78Stepper stepper(two_body, 0.0, kepler_state(a, e, inc, 0.0), s);
  const double t_end = 100.0 * period;
  while (stepper.t() < t_end) stepper.step(t_end);
  const Vec6d truth = kepler_state(a, e, inc, t_end);
  const double pos_err = (stepper.y().head<3>() - truth.head<3>()).norm();
  // Local errors bounded by 1e-9 m accumulate over 100 orbits, mostly along track; measured 0.6 mm.
  // 1 cm leaves room for compiler differences and is far below what one wrong coefficient gives
  // (the method drops to low order: km-level errors).
  EXPECT_LT(pos_err, 1e-2) << "steps " << stepper.accepted_steps();
  // Dense output inside the last step agrees with Kepler too (same accuracy as the step).
  const double t_mid = 0.5 * (stepper.t_previous() + stepper.t());
  const Vec6d mid = stepper.state_at(t_mid);
  EXPECT_LT((mid.head<3>() - kepler_state(a, e, inc, t_mid).head<3>()).norm(), 1e-2);
}

TEST(TwoBody, Rk4MatchesKeplerOver100Orbits) {
  const double a = 7000e3, e = 0.1, inc = 0.9;
  const double period = 2.0 * M_PI * std::sqrt(a * a * a / mu);
  sk::propagate::Rk4Stepper stepper(two_body, 0.0, kepler_state(a, e, inc, 0.0), 5.0);
  const double t_end = 100.0 * period;
  while (stepper.t() < t_end) stepper.step(t_end);
  const Vec6d truth = kepler_state(a, e, inc, t_end);
  // RK4 at h = 5 s (≈1180 steps per orbit) has a global along-track error of order
  // 100·2π·a·C(nh)^4; measured ≈ 0.5 m. The bound of 5 m fails for h = 10 s (16× larger error),
  // so it checks the method, not just that it runs.
  EXPECT_LT((stepper.y().head<3>() - truth.head<3>()).norm(), 5.0);
}

// Global error after one orbit at fixed step h, for a given step function.
template <class Step>
double one_orbit_error(Step step, double h) {
  const double a = 8000e3, e = 0.2, inc = 0.5;
  const double period = 2.0 * M_PI * std::sqrt(a * a * a / mu);
  const int n = static_cast<int>(std::round(period / h));
  const double hh = period / n;
  Vec6d y = kepler_state(a, e, inc, 0.0);
  auto f = two_body;
  for (int k = 0; k < n; ++k) y = step(f, k * hh, y, hh);
  return (y.head<3>() - kepler_state(a, e, inc, period).head<3>()).norm();
}

TEST(Convergence, Rk4GlobalErrorScalesAsHToTheFourth) {
  auto step = [](auto& f, double t, const Vec6d& y, double h) {
    return sk::propagate::rk4_step(f, t, y, h);
  };
  const double e1 = one_orbit_error(step, 20.0);
  const double e2 = one_orbit_error(step, 10.0);
  const double order = std::log2(e1 / e2);
  // Asymptotic order 4; at these steps the next term still contributes a few percent.
  EXPECT_NEAR(order, 4.0, 0.2) << e1 << " " << e2;
}

TEST(Convergence, Rkf78EighthOrderSolutionScalesAsHToTheEighth) {
  auto step = [](auto& f, double t, const Vec6d& y, double h) {
    return sk::propagate::rkf78_step(f, t, y, h);
  };
  // Steps large enough that the error (≈ 1 m … 1 cm) stays far above rounding (≈ 1e-8 m).
  const double e1 = one_orbit_error(step, 400.0);
  const double e2 = one_orbit_error(step, 200.0);
  const double order = std::log2(e1 / e2);
  EXPECT_NEAR(order, 8.0, 0.5) << e1 << " " << e2;
}

TEST(Rkf78Stepper, LandsExactlyOnTheLimitAndIntegratesBackwards) {
  sk::propagate::AdaptiveSettings s;
  s.abs_tol = 1e-9;
  const Vec6d y0 = kepler_state(7000e3, 0.01, 0.3, 0.0);
  sk::propagate::Rkf78Stepper stepper(two_body, 0.0, y0, s);
  while (stepper.t() < 1234.5) stepper.step(1234.5);
  EXPECT_EQ(stepper.t(), 1234.5);
  while (stepper.t() > 0.0) stepper.step(0.0);
  EXPECT_EQ(stepper.t(), 0.0);
  // Forward and back with 1e-9 tolerances: back at the start to well below a millimetre.
  EXPECT_LT((stepper.y().head<3>() - y0.head<3>()).norm(), 1e-4);
}

}  // namespace
