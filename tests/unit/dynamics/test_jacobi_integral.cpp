// Conservation of the Jacobi integral J = ½|v|² − U(R(t) r) − ω·(r × v) for a satellite in a
// gravity field that rotates uniformly about z (no Sun, Moon or time-varying Earth orientation): a
// physical law, so it checks the integrator and the consistency of the gravity field's acceleration
// with its potential at the same time.
#include <gtest/gtest.h>

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/env/gravity.hpp"
#include "sk/propagate/runge_kutta.hpp"

namespace {

using namespace sk;

TEST(JacobiIntegral, ConservedInAUniformlyRotatingTenByTenField) {
  const SphericalHarmonicGravity field(default_gravity_model(), 10, 10);
  const double w = constants::earth_rotation_rate;
  auto rot = [w](double t) { return Mat3d(Eigen::AngleAxisd(-w * t, Vec3d::UnitZ()).toRotationMatrix()); };
  auto f = [&](double t, const Vec6d& y) {
    const Mat3d R = rot(t);  // inertial → body-fixed
    Vec6d d;
    d.head<3>() = y.tail<3>();
    d.tail<3>() = R.transpose() * field.acceleration(Vec3d(R * y.head<3>()));
    return d;
  };
  auto jacobi = [&](double t, const Vec6d& y) {
    const Vec3d r = y.head<3>(), v = y.tail<3>();
    return 0.5 * v.squaredNorm() - field.potential(Vec3d(rot(t) * r)) - w * r.cross(v).z();
  };
  // A low, eccentric, inclined orbit so that the field's harmonics matter (J2 alone would give a
  // conserved J trivially too, but tesserals make the problem non-autonomous in inertial axes).
  Vec6d y0;
  y0 << 7000e3, 0.0, 500e3, 0.0, 6.5e3, 3.5e3;
  propagate::AdaptiveSettings s;
  s.abs_tol = 1e-8;
  s.rel_tol = 1e-14;
  propagate::Rkf78Stepper stepper(f, 0.0, y0, s);
  const double j0 = jacobi(0.0, y0);
  double worst = 0.0;
  for (int k = 1; k <= 10; ++k) {
    const double t = k * 8640.0;
    while (stepper.t() < t) stepper.step(t);
    worst = std::max(worst, std::abs(jacobi(t, stepper.y()) - j0));
  }
  // |J| ≈ 2.9e7 m²/s²; position errors of the integration (≈ 1e-5 m) change J by |a|·δr ≈ 1e-4.
  // Without tesserals in the field or with a wrong rotation sign J drifts by ≫ 1 m²/s².
  EXPECT_LT(worst / std::abs(j0), 1e-10) << worst;
}

}  // namespace
