// Keplerian elements ↔ Cartesian. Outside truths: Vallado (4th ed.) Example 2-6, Curtis (3rd ed.)
// Examples 4.3 and 4.7, and the analytic RTN/perifocal geometry; round trips at machine precision.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/orbit/keplerian.hpp"

namespace {

using namespace sk::orbit;
using sk::Vec3d;
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = sk::constants::pi;
constexpr double deg = sk::constants::deg;
constexpr double km = 1000.0;

double angle_diff(double a, double b) { return std::remainder(a - b, 2.0 * pi); }

TEST(Keplerian, ValladoExample2_6) {
  // Vallado, Fundamentals of Astrodynamics and Applications, 4th ed., Example 2-6 (RV2COE), with
  // μ = 398600.4418 km³/s². e, Ω, ω, ν: half a unit of the last printed digit.
  // a, p and i: the book prints a = 36127.343 km, p = 11067.790 km, i = 87.870°, but the printed
  // r, v give a = 36127.3376 km, p = 11067.7983 km, i = 87.86913° (checked independently with the
  // plain textbook formulas in Python: i = acos(h_z/|h|)). Rounding of the printed inputs
  // (0.5 m, 0.5 mm/s) moves i by < 1e-5° only, so the book's figures must come from unrounded
  // vectors. Tolerances there: 0.01 km on a and p, 0.001° on i (the size of that discrepancy).
  const double mu = 398600.4418e9;
  CartesianState<double> s;
  s.r = Vec3d(6524.834, 6862.875, 6448.296) * km;
  s.v = Vec3d(4.901327, 5.533756, -1.976341) * km;
  const Keplerian k = cartesian_to_keplerian(s, mu);
  EXPECT_NEAR(k.a / km, 36127.343, 0.01);
  EXPECT_NEAR(k.a * (1 - k.e * k.e) / km, 11067.790, 0.01);  // p
  EXPECT_NEAR(k.e, 0.832853, 0.0000005);
  EXPECT_NEAR(k.i / deg, 87.870, 0.001);
  EXPECT_NEAR(k.raan / deg + 360.0, 227.898, 0.0005);  // returned in (−180°, 180°]
  EXPECT_NEAR(k.argp / deg, 53.38, 0.005);
  EXPECT_NEAR(k.true_anomaly / deg, 92.335, 0.0005);
}

TEST(Keplerian, CurtisExample4_3) {
  // Curtis, Orbital Mechanics for Engineering Students, Example 4.3 (μ = 398600 km³/s²). Curtis
  // prints 3–4 significant digits; tolerances are half a unit of the last printed digit.
  const double mu = 398600e9;
  CartesianState<double> s;
  s.r = Vec3d(-6045, -3490, 2500) * km;
  s.v = Vec3d(-3.457, 6.618, 2.533) * km;
  const Keplerian k = cartesian_to_keplerian(s, mu);
  EXPECT_NEAR(s.r.cross(s.v).norm() / 1e6, 58310, 5);  // h, km²/s
  EXPECT_NEAR(k.i / deg, 153.2, 0.05);
  EXPECT_NEAR(k.raan / deg + 360.0, 255.3, 0.05);
  EXPECT_NEAR(k.e, 0.1712, 0.00005);
  EXPECT_NEAR(k.argp / deg, 20.07, 0.005);
  EXPECT_NEAR(k.true_anomaly / deg, 28.45, 0.005);
  EXPECT_NEAR(k.a / km, 8788, 0.5);
}

TEST(Keplerian, CurtisExample4_7Hyperbolic) {
  // Curtis Example 4.7: h = 80000 km²/s, e = 1.4, i = 30°, Ω = 40°, ω = 60°, θ = 30°, μ = 398600.
  // Book: r = (−4040, 4815, 3629) km, v = (−10.39, −4.772, 1.744) km/s (tolerance: last digit).
  const double mu = 398600e9;
  const double h = 80000e6, e = 1.4;
  Keplerian k;
  k.e = e;
  k.a = h * h / mu / (1 - e * e);
  k.i = 30 * deg;
  k.raan = 40 * deg;
  k.argp = 60 * deg;
  k.true_anomaly = 30 * deg;
  const CartesianState<double> s = keplerian_to_cartesian(k, mu);
  EXPECT_NEAR(s.r(0) / km, -4040, 0.5);
  EXPECT_NEAR(s.r(1) / km, 4815, 0.5);
  EXPECT_NEAR(s.r(2) / km, 3629, 0.5);
  EXPECT_NEAR(s.v(0) / km, -10.39, 0.005);
  EXPECT_NEAR(s.v(1) / km, -4.772, 0.0005);
  EXPECT_NEAR(s.v(2) / km, 1.744, 0.0005);
  // And back, to machine precision (relative 1e-14 on a, 1e-14 rad on angles).
  const Keplerian back = cartesian_to_keplerian(s, mu);
  EXPECT_NEAR(back.a / k.a, 1.0, 1e-14);
  EXPECT_NEAR(back.e, e, 1e-14);
  EXPECT_NEAR(back.i, k.i, 1e-14);
  EXPECT_NEAR(back.raan, k.raan, 1e-14);
  EXPECT_NEAR(back.argp, k.argp, 1e-14);
  EXPECT_NEAR(back.true_anomaly, k.true_anomaly, 1e-14);
}

TEST(Keplerian, PositionAndVelocityMatchPerifocalGeometry) {
  // Independent check of the rotation: |r| = p/(1 + e cos ν), r·ĥ = 0, ĥ = (sinΩ sin i,
  // −cosΩ sin i, cos i), and the direction of r at argument of latitude u = ω + ν,
  // r̂ = (cosΩ cos u − sinΩ sin u cos i, sinΩ cos u + cosΩ sin u cos i, sin u sin i).
  Keplerian k{7.2e6, 0.13, 1.1, -2.0, 0.7, 2.2};
  const CartesianState<double> s = keplerian_to_cartesian(k);
  const double p = k.a * (1 - k.e * k.e);
  const double u = k.argp + k.true_anomaly;
  const Vec3d r_hat(std::cos(k.raan) * std::cos(u) - std::sin(k.raan) * std::sin(u) * std::cos(k.i),
                    std::sin(k.raan) * std::cos(u) + std::cos(k.raan) * std::sin(u) * std::cos(k.i),
                    std::sin(u) * std::sin(k.i));
  const Vec3d h_hat(std::sin(k.raan) * std::sin(k.i), -std::cos(k.raan) * std::sin(k.i),
                    std::cos(k.i));
  EXPECT_NEAR(s.r.norm(), p / (1 + k.e * std::cos(k.true_anomaly)), 1e-15 * s.r.norm() * 8);
  EXPECT_LT((s.r.normalized() - r_hat).norm(), 8 * eps);
  EXPECT_LT((s.r.cross(s.v).normalized() - h_hat).norm(), 8 * eps);
  // Vis-viva and angular momentum h = √(μ p).
  const double mu = sk::constants::gm_earth;
  EXPECT_NEAR(s.v.squaredNorm(), mu * (2 / s.r.norm() - 1 / k.a), 8 * eps * s.v.squaredNorm());
  EXPECT_NEAR(s.r.cross(s.v).norm(), std::sqrt(mu * p), 8 * eps * std::sqrt(mu * p));
}

TEST(Keplerian, RoundTripsAtMachinePrecision) {
  // Random elliptic orbits. Cartesian → elements → Cartesian: the error is set by the vis-viva
  // subtraction (relative error of 1/a ≈ eps/(1−e)) and by atan2 (eps): bound 16 eps / (1 − e)
  // relative on |r| and |v|. Elements → Cartesian → elements, away from the singular cases
  // (e ≥ 0.01, sin i ≥ 0.01) where ω and Ω are well conditioned (error ≈ eps/e, eps/sin i): 1e-12.
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    Keplerian k;
    k.a = 6.6e6 + 4e7 * U(rng);
    k.e = 0.01 + 0.89 * U(rng);
    k.i = 0.01 + (pi - 0.02) * U(rng);
    k.raan = pi * (2 * U(rng) - 1);
    k.argp = pi * (2 * U(rng) - 1);
    k.true_anomaly = pi * (2 * U(rng) - 1);
    const CartesianState<double> s = keplerian_to_cartesian(k);
    const Keplerian back = cartesian_to_keplerian(s);
    const double tol_angle = 1e-12;
    ASSERT_NEAR(back.a / k.a, 1.0, 16 * eps / (1 - k.e));
    ASSERT_NEAR(back.e, k.e, 1e-14);
    ASSERT_NEAR(back.i, k.i, tol_angle);
    ASSERT_NEAR(angle_diff(back.raan, k.raan), 0.0, tol_angle);
    ASSERT_NEAR(angle_diff(back.argp, k.argp), 0.0, tol_angle);
    ASSERT_NEAR(angle_diff(back.true_anomaly, k.true_anomaly), 0.0, tol_angle);
    const CartesianState<double> s2 = keplerian_to_cartesian(back);
    ASSERT_LT((s2.r - s.r).norm(), 16 * eps / (1 - k.e) * s.r.norm());
    ASSERT_LT((s2.v - s.v).norm(), 16 * eps / (1 - k.e) * s.v.norm());
  }
}

struct SingularCase {
  const char* name;
  Keplerian in;
  double raan, argp, nu;  // expected convention-fixed angles
};

TEST(Keplerian, SingularCasesFollowTheDocumentedConventions) {
  // e = 0: ω = 0 and ν = argument of latitude; i = 0: Ω = 0, ω = longitude of periapsis ϖ = Ω + ω;
  // i = π: Ω = 0, ω = ω − Ω (the orbit runs clockwise seen from +z, so the periapsis lies at angle
  // Ω − ω from x); circular and equatorial: ν = u + Ω (prograde) or u − Ω (retrograde), u = ω + ν.
  // Angles to 1e-14 rad, a relative 16 eps, e absolute 1e-15 (rounding of the e vector).
  const double a = 42164e3;
  const SingularCase cases[] = {
      {"circular", {a, 0.0, 0.5, 0.7, 0.3, 0.2}, 0.7, 0.0, 0.5},
      {"equatorial", {a, 0.1, 0.0, 0.7, 0.3, 0.2}, 0.0, 1.0, 0.2},
      {"retrograde equatorial", {a, 0.1, pi, 0.7, 0.3, 0.2}, 0.0, -0.4, 0.2},
      {"circular equatorial", {a, 0.0, 0.0, 0.7, 0.3, 0.2}, 0.0, 0.0, 1.2},
      {"circular retrograde equatorial", {a, 0.0, pi, 0.7, 0.3, 0.2}, 0.0, 0.0, -0.2},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const CartesianState<double> s = keplerian_to_cartesian(c.in);
    const Keplerian k = cartesian_to_keplerian(s);
    EXPECT_NEAR(k.a / c.in.a, 1.0, 16 * eps);
    EXPECT_NEAR(k.e, c.in.e, 1e-15);
    EXPECT_NEAR(k.i, c.in.i, 1e-14);
    EXPECT_NEAR(k.raan, c.raan, 1e-14);
    EXPECT_NEAR(angle_diff(k.argp, c.argp), 0.0, 1e-14);
    EXPECT_NEAR(angle_diff(k.true_anomaly, c.nu), 0.0, 1e-14);
    const CartesianState<double> s2 = keplerian_to_cartesian(k);
    EXPECT_LT((s2.r - s.r).norm(), 16 * eps * s.r.norm());
    EXPECT_LT((s2.v - s.v).norm(), 16 * eps * s.v.norm());
  }
}

TEST(Keplerian, RejectsParabolicAndInconsistentInput) {
  Keplerian parabolic{7e6, 1.0, 0.1, 0, 0, 0};
  EXPECT_THROW(keplerian_to_cartesian(parabolic), sk::InputError);
  Keplerian wrong_sign{-7e6, 0.5, 0.1, 0, 0, 0};
  EXPECT_THROW(keplerian_to_cartesian(wrong_sign), sk::InputError);
  Keplerian beyond_asymptote{-7e6, 2.0, 0.1, 0, 0, 2.2};  // |ν| must be < acos(−1/e) = 120°
  EXPECT_THROW(keplerian_to_cartesian(beyond_asymptote), sk::InputError);
  Keplerian nan_e{7e6, std::nan(""), 0.1, 0, 0, 0};
  EXPECT_THROW(keplerian_to_cartesian(nan_e), sk::InputError);
  Keplerian nan_angle{7e6, 0.1, 0.1, 0, std::nan(""), 0};
  EXPECT_THROW(keplerian_to_cartesian(nan_angle), sk::InputError);

  const double mu = sk::constants::gm_earth;
  CartesianState<double> escape;
  escape.r = Vec3d(7e6, 0, 0);
  escape.v = Vec3d(0, std::sqrt(2 * mu / 7e6), 0);
  EXPECT_THROW(cartesian_to_keplerian(escape), sk::InputError);
  CartesianState<double> radial;
  radial.r = Vec3d(7e6, 0, 0);
  radial.v = Vec3d(1e3, 0, 0);
  EXPECT_THROW(cartesian_to_keplerian(radial), sk::InputError);
  CartesianState<double> nan_state;
  nan_state.r = Vec3d(std::nan(""), 0, 0);
  nan_state.v = Vec3d(0, 7e3, 0);
  EXPECT_THROW(cartesian_to_keplerian(nan_state), sk::InputError);
}

}  // namespace
