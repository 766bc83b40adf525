// The templated formulas with a non-double scalar: a minimal forward-mode dual number (value and
// one derivative) stands in for the DA type and checks (a) that the templates compile with a custom
// scalar found by ADL, with constant_part() for the branches, and (b) that their derivatives match
// analytic ones: ∂r/∂a = r/a, ∂v/∂a = −v/(2a), ∂r/∂ν = v r²/h (Kepler geometry), ∂a/∂|v| =
// 2a²|v|/μ (vis-viva), d(r, λ, φ)/dt = (ṙ, λ̇, φ̇), and identity for elements → Cartesian → elements.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "sk/core/constants.hpp"

namespace dual_test {

struct Dual {
  double v = 0.0;  // value
  double d = 0.0;  // derivative
  Dual() = default;
  Dual(double value, double derivative = 0.0) : v(value), d(derivative) {}  // NOLINT: implicit
  Dual& operator+=(const Dual& o) { return *this = Dual(v + o.v, d + o.d); }
  Dual& operator-=(const Dual& o) { return *this = Dual(v - o.v, d - o.d); }
  Dual& operator*=(const Dual& o) { return *this = Dual(v * o.v, d * o.v + v * o.d); }
  Dual& operator/=(const Dual& o) {
    return *this = Dual(v / o.v, (d * o.v - v * o.d) / (o.v * o.v));
  }
};
inline Dual operator+(Dual a, const Dual& b) { return a += b; }
inline Dual operator-(Dual a, const Dual& b) { return a -= b; }
inline Dual operator*(Dual a, const Dual& b) { return a *= b; }
inline Dual operator/(Dual a, const Dual& b) { return a /= b; }
inline Dual operator-(const Dual& a) { return Dual(-a.v, -a.d); }
inline bool operator==(const Dual& a, const Dual& b) { return a.v == b.v && a.d == b.d; }
inline double constant_part(const Dual& x) { return x.v; }
inline Dual sin(const Dual& x) { return Dual(std::sin(x.v), std::cos(x.v) * x.d); }
inline Dual cos(const Dual& x) { return Dual(std::cos(x.v), -std::sin(x.v) * x.d); }
inline Dual sqrt(const Dual& x) {
  const double s = std::sqrt(x.v);
  return Dual(s, 0.5 * x.d / s);
}
inline Dual atan(const Dual& x) { return Dual(std::atan(x.v), x.d / (1.0 + x.v * x.v)); }
inline Dual atan2(const Dual& y, const Dual& x) {
  return Dual(std::atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / (x.v * x.v + y.v * y.v));
}

}  // namespace dual_test

namespace Eigen {
template <>
struct NumTraits<dual_test::Dual> : NumTraits<double> {
  using Real = dual_test::Dual;
  using NonInteger = dual_test::Dual;
  using Nested = dual_test::Dual;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 4
  };
};
}  // namespace Eigen

#include "sk/orbit/kepler.hpp"
#include "sk/orbit/keplerian.hpp"
#include "sk/orbit/spherical.hpp"

namespace {

using dual_test::Dual;
using namespace sk::orbit;
using sk::Vec3d;
constexpr double mu = sk::constants::gm_earth;

const Keplerian base{2.4e7, 0.35, 0.8, 1.1, -0.4, 2.0};

KeplerianElements<Dual> seeded(int which) {
  const double x[6] = {base.a, base.e, base.i, base.raan, base.argp, base.true_anomaly};
  Dual y[6];
  for (int k = 0; k < 6; ++k) y[k] = Dual(x[k], k == which ? 1.0 : 0.0);
  return {y[0], y[1], y[2], y[3], y[4], y[5]};
}

Vec3d value(const sk::Vec3<Dual>& x) { return {x(0).v, x(1).v, x(2).v}; }
Vec3d derivative(const sk::Vec3<Dual>& x) { return {x(0).d, x(1).d, x(2).d}; }

TEST(GenericScalar, KeplerianToCartesianDerivativesMatchKeplerGeometry) {
  // 1e-14 relative: each derivative is a handful of rounded operations.
  const CartesianState<Dual> sa = keplerian_to_cartesian(seeded(0), mu);
  const Vec3d r = value(sa.r), v = value(sa.v);
  EXPECT_LT((derivative(sa.r) - r / base.a).norm(), 1e-14 * r.norm() / base.a);
  EXPECT_LT((derivative(sa.v) + v / (2 * base.a)).norm(), 1e-14 * v.norm() / base.a);
  const CartesianState<Dual> snu = keplerian_to_cartesian(seeded(5), mu);
  const Vec3d drdnu = v * r.squaredNorm() / r.cross(v).norm();
  EXPECT_LT((derivative(snu.r) - drdnu).norm(), 1e-14 * drdnu.norm());
  // Values equal the double instantiation bit for bit (same operations).
  const CartesianState<double> sd = keplerian_to_cartesian(base, mu);
  EXPECT_EQ(r, sd.r);
  EXPECT_EQ(v, sd.v);
}

TEST(GenericScalar, ElementsToCartesianToElementsHasIdentityJacobian) {
  // Chain rule through both templates: ∂(elements)/∂(elements) = I to 1e-11 in the elements' units
  // (observed ≤ 1e-15; the products |∂x/∂e| · |∂e/∂x| inside reach ~1e4).
  for (int which = 0; which < 6; ++which) {
    const KeplerianElements<Dual> back =
        cartesian_to_keplerian(keplerian_to_cartesian(seeded(which), mu), mu);
    const Dual out[6] = {back.a, back.e, back.i, back.raan, back.argp, back.true_anomaly};
    for (int k = 0; k < 6; ++k) {
      const double expected = k == which ? 1.0 : 0.0;
      // Units of ∂(element k)/∂(element which): metres for a, 1 for e and the angles.
      const double scale = (k == 0 ? base.a : 1.0) / (which == 0 ? base.a : 1.0);
      EXPECT_NEAR(out[k].d, expected, 1e-11 * scale)
          << "d element " << k << " / d element " << which;
    }
  }
}

TEST(GenericScalar, VisVivaDerivative) {
  // Perturb the speed along v̂: ∂a/∂|v| = 2a²|v|/μ.
  const CartesianState<double> s = keplerian_to_cartesian(base, mu);
  const Vec3d v_hat = s.v.normalized();
  CartesianState<Dual> sd;
  for (int k = 0; k < 3; ++k) {
    sd.r(k) = Dual(s.r(k));
    sd.v(k) = Dual(s.v(k), v_hat(k));
  }
  const KeplerianElements<Dual> k = cartesian_to_keplerian(sd, mu);
  const double expected = 2 * k.a.v * k.a.v * s.v.norm() / mu;
  EXPECT_NEAR(k.a.d / expected, 1.0, 1e-14);
}

TEST(GenericScalar, SphericalRatesAreTheDerivativesOfTheCoordinates) {
  // Seed the position with its velocity: d(r, λ, φ)/dε = (ṙ, λ̇, φ̇) of the double conversion.
  CartesianState<double> s;
  s.r = Vec3d(2.1e7, -3.3e7, 1.2e7);
  s.v = Vec3d(1.5e3, 0.8e3, -2.2e3);
  CartesianState<Dual> sd;
  for (int k = 0; k < 3; ++k) sd.r(k) = Dual(s.r(k), s.v(k));
  const SphericalState<Dual> qd = ecef_to_spherical(sd);
  const SphericalState<double> q = ecef_to_spherical(s);
  EXPECT_NEAR(qd.r.d, q.r_dot, 1e-14 * std::abs(q.r_dot));
  EXPECT_NEAR(qd.lon.d, q.lon_dot, 1e-14 * std::abs(q.lon_dot));
  EXPECT_NEAR(qd.lat.d, q.lat_dot, 1e-14 * std::abs(q.lat_dot));
}

TEST(GenericScalar, KeplerRefinementCarriesTheDerivative) {
  // dE/dM = 1/(1 − e cos E) from implicit differentiation of Kepler's equation.
  const double e = 0.6, M = 1.3;
  const double E0 = eccentric_from_mean(M, e);
  const Dual E = eccentric_from_mean_refine(Dual(M, 1.0), Dual(e), E0, 3);
  EXPECT_NEAR(E.v, E0, 1e-15);
  EXPECT_NEAR(E.d, 1.0 / (1.0 - e * std::cos(E0)), 1e-14);
}

}  // namespace
