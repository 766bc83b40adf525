// Taylor coefficients of the elementary functions against closed forms (derivative formulas and
// classical Maclaurin series) and against inverse-function identities at non-zero expansion points.
// Tolerances are a few ulps of the largest coefficient involved: the expansions are computed by
// recurrences of O(order) floating-point operations, so 1e-14 relative is a machine-precision bound.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/da/da.hpp"

namespace {

using sk::da::DA;
constexpr int kOrder = 12;

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

// Coefficient of dx^k of a one-variable DA.
double c(const DA& a, int k) { return a.coefficient(std::vector<int>{k}); }

DA x_at(double a0) { return DA::variable(sk::da::make_context(kOrder, 1), 0, a0); }

void expect_coefficients(const DA& a, const std::function<double(int)>& expected, double tol,
                         const char* what) {
  for (int k = 0; k <= kOrder; ++k) {
    const double e = expected(k);
    EXPECT_NEAR(c(a, k), e, tol * std::max(1.0, std::abs(e))) << what << " k=" << k;
  }
}

TEST(DaFunctions, ClosedFormDerivatives) {
  const double a0 = 0.7;
  const DA x = x_at(a0);
  expect_coefficients(exp(x), [&](int k) { return std::exp(a0) / factorial(k); }, 1e-15, "exp");
  expect_coefficients(
      log(x),
      [&](int k) { return k == 0 ? std::log(a0) : std::pow(-1.0, k + 1) / (k * std::pow(a0, k)); },
      1e-14, "log");
  // sin^(k)(a0) = sin(a0 + k pi/2).
  expect_coefficients(sin(x), [&](int k) { return std::sin(a0 + k * std::numbers::pi / 2) / factorial(k); },
                      1e-15, "sin");
  expect_coefficients(cos(x), [&](int k) { return std::cos(a0 + k * std::numbers::pi / 2) / factorial(k); },
                      1e-15, "cos");
  expect_coefficients(
      sinh(x), [&](int k) { return (k % 2 ? std::cosh(a0) : std::sinh(a0)) / factorial(k); }, 1e-15,
      "sinh");
  expect_coefficients(
      cosh(x), [&](int k) { return (k % 2 ? std::sinh(a0) : std::cosh(a0)) / factorial(k); }, 1e-15,
      "cosh");
  // Generalised binomial: (a0 + t)^p = sum C(p, k) a0^(p-k) t^k.
  auto binom = [&](double p) {
    return [=](int k) {
      double b = 1.0;
      for (int j = 0; j < k; ++j) b *= (p - j) / (j + 1);
      return b * std::pow(a0, p - k);
    };
  };
  expect_coefficients(sqrt(x), binom(0.5), 1e-14, "sqrt");
  expect_coefficients(pow(x, 2.5), binom(2.5), 1e-14, "pow 2.5");
  expect_coefficients(pow(x, -1.5), binom(-1.5), 1e-14, "pow -1.5");
  expect_coefficients(pow(x, -3), binom(-3.0), 1e-14, "pow -3");
  expect_coefficients(cbrt(x), binom(1.0 / 3.0), 1e-14, "cbrt");
  expect_coefficients(1.0 / x, binom(-1.0), 1e-14, "reciprocal");
  // d^n/dx^n atan x = (-1)^(n-1) (n-1)! sin^n(theta) sin(n theta), theta = acot(x).
  const double theta = std::numbers::pi / 2 - std::atan(a0);
  expect_coefficients(
      atan(x),
      [&](int k) {
        if (k == 0) return std::atan(a0);
        return std::pow(-1.0, k - 1) * factorial(k - 1) * std::pow(std::sin(theta), k) *
               std::sin(k * theta) / factorial(k);
      },
      1e-14, "atan");
}

TEST(DaFunctions, MaclaurinSeries) {
  const DA x = x_at(0.0);
  // tan and tanh: coefficients 1, 1/3, 2/15, 17/315, 62/2835, 1382/155925 (Bernoulli numbers).
  const std::vector<double> tan_odd = {1.0, 1.0 / 3, 2.0 / 15, 17.0 / 315, 62.0 / 2835,
                                       1382.0 / 155925};
  const DA t = tan(x), th = tanh(x);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(c(t, 2 * j + 1), tan_odd[j], 1e-15) << j;
    EXPECT_NEAR(c(th, 2 * j + 1), (j % 2 ? -1 : 1) * tan_odd[j], 1e-15) << j;
    EXPECT_EQ(c(t, 2 * j), 0.0);
  }
  // asin x = sum (2j)! / (4^j (j!)^2 (2j+1)) x^(2j+1); asinh alternates; atanh = sum x^(2j+1)/(2j+1).
  const DA as = asin(x), ash = asinh(x), ath = atanh(x), ac = acos(x), at = atan(x);
  for (int j = 0; 2 * j + 1 <= kOrder; ++j) {
    const double a = factorial(2 * j) / (std::pow(4.0, j) * factorial(j) * factorial(j) * (2 * j + 1));
    EXPECT_NEAR(c(as, 2 * j + 1), a, 1e-15) << j;
    EXPECT_NEAR(c(ash, 2 * j + 1), (j % 2 ? -a : a), 1e-15) << j;
    EXPECT_NEAR(c(ath, 2 * j + 1), 1.0 / (2 * j + 1), 1e-15) << j;
    EXPECT_NEAR(c(at, 2 * j + 1), (j % 2 ? -1.0 : 1.0) / (2 * j + 1), 1e-15) << j;
    EXPECT_NEAR(c(ac, 2 * j + 1), -a, 1e-15) << j;
  }
  EXPECT_NEAR(c(ac, 0), std::numbers::pi / 2, 1e-16);
}

// f^-1(f(x)) = x at non-zero points: every coefficient beyond the linear one must vanish. This
// checks the expansion of each function about a0 against its independently coded inverse.
TEST(DaFunctions, InverseIdentitiesAwayFromZero) {
  const auto identity_error = [](const DA& round_trip, const DA& x) {
    return norm_max(round_trip - x);
  };
  const DA x = x_at(0.3), y = x_at(1.7), z = x_at(-0.45);
  EXPECT_LT(identity_error(asin(sin(x)), x), 1e-13);
  EXPECT_LT(identity_error(acos(cos(y)), y), 1e-13);
  EXPECT_LT(identity_error(atan(tan(z)), z), 1e-13);
  EXPECT_LT(identity_error(log(exp(y)), y), 1e-13);
  EXPECT_LT(identity_error(exp(log(y)), y), 1e-13);
  EXPECT_LT(identity_error(asinh(sinh(z)), z), 1e-13);
  EXPECT_LT(identity_error(acosh(cosh(y)), y), 1e-13);
  EXPECT_LT(identity_error(atanh(tanh(x)), x), 1e-13);
  EXPECT_LT(identity_error(pow(cbrt(z), 3), z), 1e-13);
  EXPECT_LT(identity_error(sqrt(y) * sqrt(y), y), 1e-13);
  EXPECT_LT(norm_max(sin(x) * sin(x) + cos(x) * cos(x) - 1.0), 1e-14);
  EXPECT_LT(norm_max(cosh(z) * cosh(z) - sinh(z) * sinh(z) - 1.0), 1e-14);
  // 1.7 is near pi/2: the coefficients reach 4e11, so the bound is relative.
  EXPECT_LT(norm_max(tan(y) - sin(y) / cos(y)), 1e-14 * norm_max(tan(y)));
  EXPECT_LT(norm_max(pow(y, 2.5) - y * y * sqrt(y)), 1e-14 * norm_max(pow(y, 2.5)));
  EXPECT_LT(norm_max(pow(y, DA(1.3)) - pow(y, 1.3)), 1e-14 * norm_max(pow(y, 1.3)));
  EXPECT_LT(norm_max(pow(2.0, y) - exp(y * std::log(2.0))), 1e-14 * norm_max(pow(2.0, y)));
  EXPECT_LT(norm_max(log10(y) - log(y) / std::log(10.0)), 1e-15);
  EXPECT_LT(norm_max(hypot(y, x) - sqrt(x * x + y * y)), 1e-15);
}

TEST(DaFunctions, MultivariateSinOfSum) {
  // sin(x + y) about a0: the coefficient of dx^i dy^j is sin^(i+j)(a0) / (i! j!).
  const auto ctx = sk::da::make_context(9, 2);
  const double a0 = 1.1;
  const DA s = sin(DA::variable(ctx, 0, 0.4) + DA::variable(ctx, 1, 0.7));
  for (int i = 0; i <= 9; ++i)
    for (int j = 0; i + j <= 9; ++j)
      EXPECT_NEAR(s.coefficient(std::vector<int>{i, j}),
                  std::sin(a0 + (i + j) * std::numbers::pi / 2) / (factorial(i) * factorial(j)), 1e-15)
          << i << " " << j;
}

TEST(DaFunctions, Atan2AllQuadrants) {
  const auto ctx = sk::da::make_context(6, 2);
  for (auto [y0, x0] : std::vector<std::pair<double, double>>{
           {0.3, 2.0}, {2.0, 0.3}, {2.0, -0.3}, {0.3, -2.0}, {-0.3, -2.0}, {-2.0, -0.3}, {-2.0, 0.3}}) {
    const DA y = DA::variable(ctx, 0, y0), x = DA::variable(ctx, 1, x0);
    const DA a = atan2(y, x);
    EXPECT_DOUBLE_EQ(a.cons(), std::atan2(y0, x0));
    // Away from the constant part, atan2(y, x) = atan(y / x) + const: compare the variations. The
    // reference loses digits in proportion to the coefficients of the quotient (x0 = 0.3 gives
    // 2 / 0.3^7 ~ 1e4 at order 6), so the tolerance is 1e-14 times the larger quotient norm.
    const DA ref = atan(y / x);
    const double tol = 1e-14 * std::max(norm_max(y / x), norm_max(x / y));
    EXPECT_LT(norm_max((a - a.cons()) - (ref - ref.cons())), tol) << y0 << " " << x0;
  }
  EXPECT_THROW(atan2(DA::variable(ctx, 0), DA::variable(ctx, 1)), sk::NumericalError);
}

TEST(DaFunctions, DomainErrorsThrow) {
  EXPECT_THROW(sqrt(x_at(-1.0)), sk::NumericalError);
  EXPECT_THROW(sqrt(x_at(0.0)), sk::NumericalError);
  EXPECT_THROW(log(x_at(0.0)), sk::NumericalError);
  EXPECT_THROW(asin(x_at(1.5)), sk::NumericalError);
  EXPECT_THROW(acosh(x_at(0.5)), sk::NumericalError);
  EXPECT_THROW(atanh(x_at(1.0)), sk::NumericalError);
  EXPECT_THROW(abs(x_at(0.0)), sk::NumericalError);
  EXPECT_THROW(pow(x_at(-2.0), 0.5), sk::NumericalError);
  EXPECT_EQ(abs(x_at(-2.0)).cons(), 2.0);
  EXPECT_EQ(c(abs(x_at(-2.0)), 1), -1.0);
  EXPECT_EQ(sqrt(DA(0.0)).cons(), 0.0);  // a pure constant has no expansion to fail
  EXPECT_TRUE(isfinite(x_at(1.0)));
  EXPECT_TRUE(isnan(x_at(std::nan(""))));
}

}  // namespace
