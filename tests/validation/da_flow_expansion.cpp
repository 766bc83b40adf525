// Flow expansion in DA (issue #3, seed-000 §2.2.3 and eqs. 4.16-4.17): a DA initial state, and a DA
// time span, propagated with the project's RKF7(8) and RK4 steppers (sk/propagate/runge_kutta.hpp)
// through a GEO force model with the EGM96 3x3 field, Sun, Moon and SRP (da_flow_model.hpp).
// Truths: the double propagation of the same steps (the map at 0 and the map evaluated at a
// deviation), the variational equations integrated in double with analytic gradients (the order-1
// map is the state transition matrix), and the equations of motion themselves (d x_f / d T = f(x_f, T)).
// Fixed steps are used so that the DA map is the Taylor expansion of one and the same discrete
// propagator: what is left between map and direct propagation is then the truncation of the series.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "sk/da/map.hpp"
#include "sk/propagate/runge_kutta.hpp"
#include "tests/validation/da_flow_model.hpp"

namespace {

using sk::da::DA;
using sk::da::DAVector;
using sk::da_flow::GeoArcModel;

constexpr double kDay = 86400.0;

template <class T>
sk::Vec6<T> propagate(const GeoArcModel& model, sk::Vec6<T> y, double span, int steps, bool rk78) {
  auto f = [&](double t, const sk::Vec6<T>& x) { return model.derivative(T(t), x); };
  const double h = span / steps;
  for (int i = 0; i < steps; ++i) {
    const double t = i * h;
    y = rk78 ? sk::propagate::rkf78_step(f, t, y, h) : sk::propagate::rk4_step(f, t, y, h);
  }
  return y;
}

// Time rescaled to tau in [0, 1]: t = tau S, dz/dtau = S f(z, tau S) (seed-000 eqs. 4.16-4.17).
template <class T, class Span>
sk::Vec6<T> propagate_rescaled(const GeoArcModel& model, sk::Vec6<T> y, const Span& span, int steps) {
  auto f = [&](double tau, const sk::Vec6<T>& x) {
    const T t = T(tau * span);
    return sk::Vec6<T>(T(span) * model.derivative(t, x));
  };
  const double h = 1.0 / steps;
  for (int i = 0; i < steps; ++i) y = sk::propagate::rkf78_step(f, i * h, y, h);
  return y;
}

sk::Vec6<DA> da_state(const sk::da::ContextPtr& ctx, const sk::Vec6d& x0) {
  sk::Vec6<DA> y;
  for (int i = 0; i < 6; ++i) y[i] = DA::variable(ctx, i, x0[i]);
  return y;
}

DAVector as_map(const sk::Vec6<DA>& y) { return DAVector(y); }

// The independent STM: the variational equations Phi' = [[0, I], [G, 0]] Phi integrated in double
// with the same steps, G = dA/dr from the field's analytic gradient (sk/env) and the closed-form
// gradients of the point masses and of SRP. A Runge-Kutta step of the augmented system is exactly the
// derivative of the step, so this matches the order-1 DA map up to rounding, with no truncation error.
using Variational = Eigen::Matrix<double, 42, 1>;

sk::Mat3d point_mass_gradient(const sk::Vec3d& d, double k) {  // d/dr of k d / |d|^3 with d = r - c
  const double dn = d.norm();
  return k * (sk::Mat3d::Identity() / (dn * dn * dn) - 3.0 * d * d.transpose() / std::pow(dn, 5));
}

Variational variational_derivative(const GeoArcModel& model, double t, const Variational& y) {
  const sk::Vec6d x = y.head<6>();
  const sk::Vec3d r = x.head<3>();
  const double theta = model.theta0 + sk::constants::earth_rotation_rate * t;
  const double c = std::cos(theta), s = std::sin(theta);
  sk::Mat3d rot;  // inertial -> rotating
  rot << c, s, 0, -s, c, 0, 0, 0, 1;
  sk::Mat3d g_bf;
  model.field->acceleration(sk::Vec3d(rot * r), &g_bf);
  const sk::Vec3d sun = model.sun(t), moon = model.moon(t);
  const double au2 = sk::constants::astronomical_unit * sk::constants::astronomical_unit;
  const sk::Mat3d g = rot.transpose() * g_bf * rot +
                      point_mass_gradient(r - sun, -sk::constants::gm_sun) +
                      point_mass_gradient(r - moon, -sk::constants::gm_moon) +
                      point_mass_gradient(r - sun, sk::constants::solar_pressure_1au *
                                                       model.cr_area_over_mass * au2);
  Variational dy;
  dy.head<6>() = model.derivative(t, x);
  for (int j = 0; j < 6; ++j) {
    const sk::Vec6d col = y.segment<6>(6 + 6 * j);
    dy.segment<3>(6 + 6 * j) = col.tail<3>();
    dy.segment<3>(9 + 6 * j) = g * col.head<3>();
  }
  return dy;
}

Eigen::MatrixXd variational_stm(const GeoArcModel& model, const sk::Vec6d& x0, double span, int steps,
                                bool rk78) {
  Variational y;
  y.head<6>() = x0;
  Eigen::Map<Eigen::Matrix<double, 6, 6>>(y.data() + 6).setIdentity();
  auto f = [&](double t, const Variational& v) { return variational_derivative(model, t, v); };
  const double h = span / steps;
  for (int i = 0; i < steps; ++i)
    y = rk78 ? sk::propagate::rkf78_step(f, i * h, y, h) : sk::propagate::rk4_step(f, i * h, y, h);
  return Eigen::Map<const Eigen::Matrix<double, 6, 6>>(y.data() + 6);
}

class DaFlowExpansion : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new GeoArcModel();
    x0_ = sk::da_flow::geo_state(60.0 * sk::constants::deg);
    const auto ctx = sk::da::make_context(6, 6);
    map_rk78_ = new DAVector(as_map(propagate(*model_, da_state(ctx, x0_), kDay, 48, true)));
  }
  static void TearDownTestSuite() {
    delete map_rk78_;
    delete model_;
  }
  static GeoArcModel* model_;
  static sk::Vec6d x0_;
  static DAVector* map_rk78_;  // order 6, one day, 48 RKF7(8) steps of 30 min
};
GeoArcModel* DaFlowExpansion::model_ = nullptr;
sk::Vec6d DaFlowExpansion::x0_;
DAVector* DaFlowExpansion::map_rk78_ = nullptr;

TEST_F(DaFlowExpansion, ConstantPartEqualsDoublePropagation) {
  const sk::Vec6d reference = propagate(*model_, x0_, kDay, 48, true);
  const Eigen::VectorXd c = sk::da::cons(*map_rk78_);
  // The constant part runs the same operations as the double propagation except that a / b is
  // a * (1 / b) in DA: one rounding per division, accumulated over 624 evaluations (observed:
  // bit-identical with this model). 1e-6 m (and 1e-10 m/s) is ~1e2 ulps of a GEO radius.
  std::printf("constant part vs double: %.3e m, %.3e m/s\n", (c.head<3>() - reference.head<3>()).norm(),
              (c.tail<3>() - reference.tail<3>()).norm());
  EXPECT_LT((c.head<3>() - reference.head<3>()).norm(), 1e-6);
  EXPECT_LT((c.tail<3>() - reference.tail<3>()).norm(), 1e-10);
}

TEST_F(DaFlowExpansion, OrderOneMapIsTheStateTransitionMatrix) {
  const Eigen::MatrixXd stm = sk::da::jacobian(*map_rk78_);
  const Eigen::MatrixXd reference = variational_stm(*model_, x0_, kDay, 48, true);
  for (int j = 0; j < 6; ++j) {
    const double rel = (stm.col(j) - reference.col(j)).norm() / reference.col(j).norm();
    std::printf("STM column %d: relative difference to the variational equations %.2e\n", j, rel);
    // Same discrete scheme, so only rounding separates them (observed <= 3e-15): 1e-12 relative is
    // a margin for the different order of operations over 624 evaluations.
    EXPECT_LT(rel, 1e-12) << "column " << j;
  }
}

TEST_F(DaFlowExpansion, ErrorFallsWithOrder) {
  // 10 km and 1 m/s deviations: far outside the linear regime of a one-day GEO arc.
  sk::Vec6d dx;
  dx << 10e3, -5e3, 2e3, 1.0, -0.5, 0.3;
  const sk::Vec6d direct = propagate(*model_, sk::Vec6d(x0_ + dx), kDay, 48, true);
  std::vector<double> error(7);
  for (int order = 1; order <= 6; ++order) {
    const Eigen::VectorXd mapped =
        sk::da::evaluate(sk::da::truncate(*map_rk78_, order), Eigen::VectorXd(dx));
    error[order] = (mapped.head<3>() - direct.head<3>()).norm();
    std::printf("order %d: position error %.3e m\n", order, error[order]);
  }
  // The series of the flow converges geometrically with a ratio of about |dr| / r ~ 3e-4 per order
  // (plus the velocity term), so every order must gain at least a factor 10 until rounding (~1e-6 m
  // on a 4e7 m coordinate) is reached.
  for (int order = 2; order <= 6; ++order) {
    if (error[order - 1] < 1e-5) break;
    EXPECT_LT(error[order], error[order - 1] / 10.0) << "order " << order;
  }
  EXPECT_GT(error[1], 1.0);     // the deviation is truly nonlinear
  EXPECT_LT(error[6], 1e-4);   // converged to well below a millimetre
}

TEST(DaFlowExpansionRk4, MapMatchesRk4PropagationAndStm) {
  const GeoArcModel model;
  const sk::Vec6d x0 = sk::da_flow::geo_state(-30.0 * sk::constants::deg);
  const auto ctx = sk::da::make_context(3, 6);
  const int steps = 144;  // 10-minute RK4 steps
  const DAVector map = as_map(propagate(model, da_state(ctx, x0), kDay, steps, false));
  const sk::Vec6d reference = propagate(model, x0, kDay, steps, false);
  EXPECT_LT((sk::da::cons(map).head<3>() - reference.head<3>()).norm(), 1e-6);  // as for RKF7(8)
  const Eigen::MatrixXd stm = sk::da::jacobian(map);
  const Eigen::MatrixXd stm_reference = variational_stm(model, x0, kDay, steps, false);
  for (int j = 0; j < 6; ++j)  // rounding only, as for RKF7(8)
    EXPECT_LT((stm.col(j) - stm_reference.col(j)).norm() / stm_reference.col(j).norm(), 1e-12);
  sk::Vec6d dx;
  dx << 1e3, 2e3, -1e3, 0.1, 0.2, -0.1;
  const sk::Vec6d direct = propagate(model, sk::Vec6d(x0 + dx), kDay, steps, false);
  double previous = 1e300;
  for (int order = 1; order <= 3; ++order) {
    const double e = (sk::da::evaluate(sk::da::truncate(map, order), Eigen::VectorXd(dx)).head<3>() -
                      direct.head<3>())
                         .norm();
    std::printf("RK4 order %d: position error %.3e m\n", order, e);
    EXPECT_LT(e, previous / 10.0);  // geometric convergence, ratio ~1e-4 (see above)
    previous = e;
  }
}

// A DA time span: the arc length T = T0 + dT is the 7th DA variable.
TEST(DaFlowExpansionTimeSpan, MapInStateAndDurationMatchesDirectPropagation) {
  const GeoArcModel model;
  const sk::Vec6d x0 = sk::da_flow::geo_state(60.0 * sk::constants::deg);
  const auto ctx = sk::da::make_context(5, 7);
  const DA span = DA::variable(ctx, 6, kDay);
  const int steps = 48;
  const DAVector map = as_map(propagate_rescaled(model, da_state(ctx, x0), span, steps));
  // d x_f / d T is the right-hand side at the end of the arc, to the integration error of the
  // 30-minute steps (~1e-9 relative).
  const sk::Vec6d xf = propagate_rescaled(model, x0, kDay, steps);
  const sk::Vec6d f_end = model.derivative(kDay, xf);
  const Eigen::MatrixXd jac = sk::da::jacobian(map);
  const double rel = (jac.col(6) - f_end).norm() / f_end.norm();
  std::printf("dx_f/dT vs f(x_f, T): relative %.2e\n", rel);
  EXPECT_LT(rel, 1e-7);
  // Evaluated at (dx, dT = 20 min), against a direct propagation over T0 + dT.
  sk::Vec6d dx;
  dx << 5e3, 5e3, -1e3, 0.5, 0.2, 0.1;
  const double dT = 1200.0;
  const sk::Vec6d direct = propagate_rescaled(model, sk::Vec6d(x0 + dx), kDay + dT, steps);
  Eigen::VectorXd point(7);
  point << dx, dT;
  double previous = 1e300;
  for (int order = 1; order <= 5; ++order) {
    const double e =
        (sk::da::evaluate(sk::da::truncate(map, order), point).head<3>() - direct.head<3>()).norm();
    std::printf("time-span map order %d: position error %.3e m\n", order, e);
    if (previous < 1e-5) break;  // rounding floor, see ErrorFallsWithOrder
    EXPECT_LT(e, previous / 10.0) << "order " << order;
    previous = e;
  }
  // In dT the series converges with a ratio of about n dT ~ 0.09 (mean motion times the offset):
  // the order-5 remainder is then below |v| dT (0.09)^5 ~ 0.2 m.
  EXPECT_LT(previous, 0.2);
}

}  // namespace
