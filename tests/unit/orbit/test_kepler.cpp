// Kepler's equation and anomaly conversions. Truth: M = E − e sin E evaluated in quadruple
// precision
// (__float128, sine by its own Taylor series, independent of the code under test), and the textbook
// cos/sin relations between true and eccentric anomaly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/orbit/kepler.hpp"

namespace {

using namespace sk::orbit;
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = sk::constants::pi;

__extension__ typedef __float128 quad;

quad quad_sin(quad x) {  // |x| ≤ 4: 40 terms leave < 1e-60
  quad term = x, sum = x;
  const quad x2 = x * x;
  for (int n = 1; n < 40; ++n) {
    term *= -x2 / quad((2 * n) * (2 * n + 1));
    sum += term;
  }
  return sum;
}
quad quad_cos(quad x) {
  quad term = 1, sum = 1;
  const quad x2 = x * x;
  for (int n = 1; n < 40; ++n) {
    term *= -x2 / quad((2 * n - 1) * (2 * n));
    sum += term;
  }
  return sum;
}

std::vector<double> test_eccentricities() {
  return {0.0, 1e-10, 1e-3, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.999, 0.9999, 0.99999, 0.999999};
}

std::vector<double> test_eccentric_anomalies() {
  std::vector<double> E;
  for (double x = 1e-12; x < 1.0; x *= 1.7) E.push_back(x);  // small E, where M → 0
  for (int k = 1; k <= 400; ++k) E.push_back(pi * k / 400.0);
  return E;
}

TEST(KeplerEquation, SolvesDenseGridToTheRoundingOfM) {
  // For each exact E: M = E − e sin E in quad precision, rounded to double. The exact root of the
  // rounded M is E* = E + (M_double − M_quad)/(1 − e cos E) (quad). The solver must reach E* to
  // 4 ulp of E*: the f(E) evaluation error is ≤ 2 eps M and M/f'(E) ≤ E on [0, π], so 4 eps E is
  // the attainable accuracy in double.
  int cases = 0;
  for (double e : test_eccentricities()) {
    for (double E : test_eccentric_anomalies()) {
      const quad Eq = E, eq = e;
      const quad Mq = Eq - eq * quad_sin(Eq);
      const double M = static_cast<double>(Mq);
      const quad fprime = 1 - eq * quad_cos(Eq);
      const double E_star = static_cast<double>(Eq + (quad(M) - Mq) / fprime);
      const double E_solved = eccentric_from_mean(M, e);
      ASSERT_NEAR(E_solved, E_star, 4.0 * eps * E_star) << "e = " << e << ", E = " << E;
      // Odd symmetry E(−M) = −E(M) exactly.
      ASSERT_EQ(eccentric_from_mean(-M, e), -E_solved);
      ++cases;
    }
  }
  EXPECT_GT(cases, 5000);
}

TEST(KeplerEquation, KeepsRevolutionsForLargeAndNegativeM) {
  // Residual of Kepler's equation in quad precision at the solution; the argument reduction of
  // M = m + 2πk costs up to eps |M|, hence the bound 4 eps |M| / (1 − e cos E) on E.
  for (double e : {0.0, 0.2, 0.95, 0.999999}) {
    for (double M : {-50.0, -7.0, -3.2, 3.2, 6.283185307179586, 7.0, 123.456, 1e4}) {
      const double E = eccentric_from_mean(M, e);
      const quad Eq = E, eq = e;
      const quad reduced = Eq - 2 * quad(pi) * quad(std::round(E / (2 * pi)));
      const quad residual = Eq - eq * quad_sin(reduced) - quad(M);
      const double fprime = static_cast<double>(1 - eq * quad_cos(reduced));
      EXPECT_LE(std::abs(static_cast<double>(residual)), 4.0 * eps * std::abs(M))
          << "e = " << e << ", M = " << M;
      EXPECT_LE(std::abs(E - M), e + 4.0 * eps * std::abs(M) / fprime);
    }
  }
}

TEST(KeplerEquation, RejectsNonEllipticEccentricityAndNaN) {
  EXPECT_THROW(eccentric_from_mean(1.0, 1.0), sk::InputError);
  EXPECT_THROW(eccentric_from_mean(1.0, 1.5), sk::InputError);
  EXPECT_THROW(eccentric_from_mean(1.0, -0.1), sk::InputError);
  EXPECT_THROW(eccentric_from_mean(1.0, std::nan("")), sk::InputError);
  EXPECT_THROW(eccentric_from_mean(std::nan(""), 0.1), sk::NumericalError);
}

TEST(KeplerEquation, GenericNewtonRefinementConvergesToTheRoot) {
  // The generic-scalar path (used with DA numbers) started 0.01 rad off must land on the quad
  // root within 4 ulp after 6 Newton steps (quadratic convergence: 1e-2 → 1e-4 → 1e-8 → 1e-16).
  for (double e : {0.01, 0.5, 0.9}) {
    for (double E : {0.1, 1.0, 2.5}) {
      const quad Mq = quad(E) - quad(e) * quad_sin(quad(E));
      const double M = static_cast<double>(Mq);
      const double E_star =
          static_cast<double>(quad(E) + (quad(M) - Mq) / (1 - quad(e) * quad_cos(quad(E))));
      const double refined = eccentric_from_mean_refine(M, e, E + 0.01, 6);
      EXPECT_NEAR(refined, E_star, 4.0 * eps * E_star);
    }
  }
}

TEST(Anomalies, TrueEccentricMatchTextbookRelations) {
  // cos ν = (cos E − e)/(1 − e cos E), sin ν = √(1−e²) sin E/(1 − e cos E) (Vallado eq. 2-9).
  // The map E → ν has derivative up to √((1+e)/(1−e)); 1e-13 rad covers e ≤ 0.99 with margin.
  for (double e : {0.0, 1e-6, 0.1, 0.5, 0.9, 0.99}) {
    for (int k = -20; k <= 20; ++k) {
      const double E = 0.157 * k;
      const double d = 1.0 - e * std::cos(E);
      const double nu_ref =
          std::atan2(std::sqrt(1.0 - e * e) * std::sin(E) / d, (std::cos(E) - e) / d);
      const double nu = true_from_eccentric(E, e);
      EXPECT_NEAR(std::remainder(nu - nu_ref, 2 * pi), 0.0, 1e-13) << e << " " << E;
      EXPECT_NEAR(eccentric_from_true(nu, e), E, 1e-13) << e << " " << E;
      // Same revolution: |ν − E| < π.
      EXPECT_LT(std::abs(nu - E), pi);
    }
  }
}

TEST(Anomalies, MeanTrueRoundTripKeepsRevolutions) {
  // Mean → true → mean over several revolutions; the condition of ν(M) is ≤ (1+e)²/(1−e²)^(3/2),
  // so 1e-12 rad for e ≤ 0.9 and |M| ≤ 40 (eps · 40 · 70 ≈ 6e-13).
  for (double e : {0.0, 0.05, 0.5, 0.9}) {
    for (double M = -40.0; M <= 40.0; M += 0.77) {
      EXPECT_NEAR(mean_from_true(true_from_mean(M, e), e), M, 1e-12) << e << " " << M;
    }
  }
}

}  // namespace
