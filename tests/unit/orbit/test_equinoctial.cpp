// Equinoctial elements. Truth: the classical path (Keplerian elements → Cartesian, independent
// formulas) and the definitions h = e sin(ω+IΩ), ..., of Danielson et al. (1995); round trips at
// machine precision including e = 0, i = 0 (I = +1) and i = π (I = −1).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/orbit/equinoctial.hpp"
#include "sk/orbit/kepler.hpp"
#include "sk/orbit/keplerian.hpp"

namespace {

using namespace sk::orbit;
using sk::Vec3d;
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = sk::constants::pi;

double angle_diff(double a, double b) { return std::remainder(a - b, 2.0 * pi); }

Keplerian random_orbit(std::mt19937_64& rng, double i_min, double i_max) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Keplerian k;
  k.a = 6.6e6 + 4e7 * U(rng);
  k.e = 0.9 * U(rng);
  k.i = i_min + (i_max - i_min) * U(rng);
  k.raan = pi * (2 * U(rng) - 1);
  k.argp = pi * (2 * U(rng) - 1);
  k.true_anomaly = pi * (2 * U(rng) - 1);
  return k;
}

TEST(Equinoctial, CartesianAgreesWithTheKeplerianPath) {
  // Keplerian → equinoctial (definitions) → Cartesian (f̂ĝŵ frame, eccentric longitude) against
  // Keplerian → Cartesian (perifocal rotation): two independent formula sets. Both are accurate to
  // a few ulps except for the true→mean→eccentric anomaly chain, conditioned by 1/(1−e): 32
  // eps/(1−e) relative.
  std::mt19937_64 rng(7);
  for (int I : {1, -1}) {
    for (int n = 0; n < 1000; ++n) {
      const Keplerian k = I == 1 ? random_orbit(rng, 0.0, pi - 0.01) : random_orbit(rng, 0.01, pi);
      const CartesianState<double> s_ref = keplerian_to_cartesian(k);
      const CartesianState<double> s = equinoctial_to_cartesian(keplerian_to_equinoctial(k, I));
      const double tol = 32 * eps / (1 - k.e);
      ASSERT_LT((s.r - s_ref.r).norm(), tol * s_ref.r.norm()) << "I = " << I << " n = " << n;
      ASSERT_LT((s.v - s_ref.v).norm(), tol * s_ref.v.norm()) << "I = " << I << " n = " << n;
    }
  }
}

TEST(Equinoctial, FromCartesianMatchesTheDefinitions) {
  // Cartesian → equinoctial directly, against the definitions evaluated on the classical elements
  // of the same state (e ≥ 0.01 so that ω is well conditioned). h, k, p, q absolute 1e-14;
  // λ 1e-12 rad (M from ν is conditioned by (1+e)²/(1−e²)^1.5 ≤ 76 at e = 0.9).
  std::mt19937_64 rng(11);
  for (int I : {1, -1}) {
    for (int n = 0; n < 1000; ++n) {
      Keplerian k = random_orbit(rng, 0.05, pi - 0.05);
      k.e = std::max(k.e, 0.01);
      const Equinoctial eq =
          cartesian_to_equinoctial(keplerian_to_cartesian(k), sk::constants::gm_earth, I);
      const double lon_peri = k.argp + I * k.raan;
      const double t = I == 1 ? std::tan(k.i / 2) : 1.0 / std::tan(k.i / 2);
      ASSERT_NEAR(eq.a / k.a, 1.0, 16 * eps / (1 - k.e));
      ASSERT_NEAR(eq.h, k.e * std::sin(lon_peri), 1e-14);
      ASSERT_NEAR(eq.k, k.e * std::cos(lon_peri), 1e-14);
      ASSERT_NEAR(eq.p, t * std::sin(k.raan), 1e-14 * (1 + t));
      ASSERT_NEAR(eq.q, t * std::cos(k.raan), 1e-14 * (1 + t));
      ASSERT_NEAR(angle_diff(eq.mean_longitude, mean_from_true(k.true_anomaly, k.e) + lon_peri),
                  0.0, 1e-12);
    }
  }
}

TEST(Equinoctial, RoundTripsIncludingCircularEquatorialAndRetrograde) {
  // Cartesian → equinoctial → Cartesian at machine precision: 32 eps/(1−e) relative (as above).
  struct Case {
    const char* name;
    Keplerian k;
    int I;
  };
  const double a = 4.2164e7;
  const Case cases[] = {
      {"circular equatorial, I=+1", {a, 0.0, 0.0, 0.0, 0.0, 1.3}, 1},
      {"circular inclined, I=+1", {a, 0.0, 0.3, 1.0, 0.0, -2.0}, 1},
      {"eccentric equatorial, I=+1", {a, 0.2, 0.0, 0.0, 1.1, 0.4}, 1},
      {"circular retrograde equatorial, I=-1", {a, 0.0, pi, 0.0, 0.0, 0.4}, -1},
      {"eccentric retrograde equatorial, I=-1", {a, 0.3, pi, 0.0, 2.1, -0.4}, -1},
      {"polar, I=+1", {7e6, 0.01, pi / 2, 0.5, 0.1, 0.2}, 1},
      {"polar, I=-1", {7e6, 0.01, pi / 2, 0.5, 0.1, 0.2}, -1},
      {"high e, I=+1", {3e7, 0.97, 1.0, 0.5, 0.1, 3.0}, 1},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const CartesianState<double> s = keplerian_to_cartesian(c.k);
    const Equinoctial eq = cartesian_to_equinoctial(s, sk::constants::gm_earth, c.I);
    const CartesianState<double> s2 = equinoctial_to_cartesian(eq);
    const double tol = 32 * eps / (1 - c.k.e);
    EXPECT_LT((s2.r - s.r).norm(), tol * s.r.norm());
    EXPECT_LT((s2.v - s.v).norm(), tol * s.v.norm());
    // Elements → Cartesian → elements, in the equinoctial set itself (no singular angle).
    const Equinoctial eq2 = cartesian_to_equinoctial(s2, sk::constants::gm_earth, c.I);
    EXPECT_NEAR(eq2.a / eq.a, 1.0, tol);
    EXPECT_NEAR(eq2.h, eq.h, 1e-15);
    EXPECT_NEAR(eq2.k, eq.k, 1e-15);
    EXPECT_NEAR(eq2.p, eq.p, 1e-15);
    EXPECT_NEAR(eq2.q, eq.q, 1e-15);
    EXPECT_NEAR(angle_diff(eq2.mean_longitude, eq.mean_longitude), 0.0, 1e-14 / (1 - c.k.e));
    // And to Keplerian and back to Cartesian through the documented singular-case conventions.
    const CartesianState<double> s3 = keplerian_to_cartesian(equinoctial_to_keplerian(eq));
    EXPECT_LT((s3.r - s.r).norm(), tol * s.r.norm());
    EXPECT_LT((s3.v - s.v).norm(), tol * s.v.norm());
  }
}

TEST(Equinoctial, RejectsSingularInclinationHyperbolaAndBadFactor) {
  const double a = 4.2164e7;
  const CartesianState<double> retro = keplerian_to_cartesian(Keplerian{a, 0.01, pi, 0, 0, 0});
  EXPECT_THROW(cartesian_to_equinoctial(retro, sk::constants::gm_earth, 1), sk::InputError);
  const CartesianState<double> prograde = keplerian_to_cartesian(Keplerian{a, 0.01, 0.0, 0, 0, 0});
  EXPECT_THROW(cartesian_to_equinoctial(prograde, sk::constants::gm_earth, -1), sk::InputError);
  EXPECT_THROW(keplerian_to_equinoctial(Keplerian{a, 0.01, pi, 0, 0, 0}, 1), sk::InputError);
  EXPECT_THROW(cartesian_to_equinoctial(prograde, sk::constants::gm_earth, 2), sk::InputError);
  const CartesianState<double> hyper = keplerian_to_cartesian(Keplerian{-a, 1.5, 0.1, 0, 0, 0});
  EXPECT_THROW(cartesian_to_equinoctial(hyper), sk::InputError);
  Equinoctial bad;
  bad.a = a;
  bad.h = 0.8;
  bad.k = 0.8;  // e > 1
  EXPECT_THROW(equinoctial_to_cartesian(bad), sk::InputError);
}

}  // namespace
