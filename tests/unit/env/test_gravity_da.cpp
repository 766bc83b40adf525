// SphericalHarmonicGravity::acceleration<sk::da::DA>: the generic code instantiated with the DA
// type gives a Taylor expansion of a(r) whose constant part is the double evaluation, whose linear
// part is the analytic gradient, and whose second-order part matches a finite difference of that
// gradient.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/da/da.hpp"
#include "sk/env/gravity.hpp"

namespace sk {
namespace {

using da::DA;

TEST(GravityDa, ExpansionMatchesDoubleGradientAndSecondDerivatives) {
  const GravityModel model =
      read_gravity_model(std::string(SK_SHARED_DATA_DIR) + "/gravity/JGM3.cof.gz");
  const SphericalHarmonicGravity field(model, 20, 20);
  const auto context = da::make_context(2, 3);
  for (const Vec3d& r0 : {Vec3d(4.1e6, -3.3e6, 4.2e6), Vec3d(0.0, 0.0, 7.0e6),
                          Vec3d(42164.12e3 * std::cos(1.3), 42164.12e3 * std::sin(1.3), 1e4)}) {
    Vec3<DA> r;
    for (int i = 0; i < 3; ++i) r(i) = DA::variable(context, i, r0(i));  // r0 + δr, δr in metres
    const Vec3<DA> a = field.acceleration(r);

    Mat3d gradient;
    const Vec3d a_double = field.acceleration(r0, &gradient);
    for (int i = 0; i < 3; ++i) {
      // Same arithmetic on the constant parts: equal to round-off (a few ulp).
      EXPECT_NEAR(a(i).cons(), a_double(i), 1e-15 * a_double.norm());
      for (int j = 0; j < 3; ++j) {
        int e[3] = {0, 0, 0};
        e[j] = 1;
        // DA differentiation is exact; the analytic gradient is a different formula (second
        // derivative series) evaluated in double: agreement to ~1e-14 of |∂a/∂r|.
        EXPECT_NEAR(a(i).coefficient(e), gradient(i, j), 1e-13 * gradient.norm()) << i << j;
      }
    }

    // Second order: coefficient of δr_j δr_k is ∂²a_i/∂r_j∂r_k (j ≠ k) or half of it (j = k).
    // Central difference of the analytic gradient, h = 50 m: truncation (h/r)² ≈ 5e-11 relative.
    const double h = 50.0;
    double scale = 0.0;
    Eigen::Matrix<double, 3, 9> fd;
    for (int k = 0; k < 3; ++k) {
      Vec3d step = Vec3d::Zero();
      step(k) = h;
      Mat3d gp, gm;
      field.acceleration(r0 + step, &gp);
      field.acceleration(r0 - step, &gm);
      const Mat3d d = (gp - gm) / (2 * h);  // d(i, j) = ∂²a_i/∂r_j∂r_k
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) fd(i, 3 * j + k) = d(i, j);
      scale = std::max(scale, d.norm());
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = j; k < 3; ++k) {
          int e[3] = {0, 0, 0};
          ++e[j];
          ++e[k];
          const double expected = (j == k ? 0.5 : 1.0) * fd(i, 3 * j + k);
          EXPECT_NEAR(a(i).coefficient(e), expected, 1e-8 * scale) << i << j << k;
        }

    // Potential and perturbation also instantiate with DA.
    EXPECT_NEAR(field.potential(r).cons(), field.potential(r0), 1e-15 * field.potential(r0));
    const Vec3<DA> p = field.perturbation_acceleration(r);
    EXPECT_NEAR(p(2).cons(), field.perturbation_acceleration(r0)(2),
                1e-20 + 1e-15 * a_double.norm());
  }
}

}  // namespace
}  // namespace sk
