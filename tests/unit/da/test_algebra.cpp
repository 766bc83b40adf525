// DA arithmetic against closed forms: monomial layout, products against multinomial expansions,
// truncation, mixed constants, division, derivative identities and the Eigen scalar interface.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/core/types.hpp"
#include "sk/da/da.hpp"

namespace {

using sk::da::DA;

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }
double binomial(int n, int k) { return factorial(n) / (factorial(k) * factorial(n - k)); }

std::vector<int> exps(const sk::da::Context& ctx, int k) {
  std::vector<int> e(ctx.nvars());
  for (int v = 0; v < ctx.nvars(); ++v) e[v] = ctx.exponent(k, v);
  return e;
}

TEST(DaContext, SizesAndIndexRoundTrip) {
  for (auto [n, o] : std::vector<std::pair<int, int>>{{1, 7}, {2, 5}, {3, 10}, {6, 4}, {7, 3}}) {
    const auto ctx = sk::da::make_context(o, n);
    EXPECT_EQ(ctx->size(), int(std::lround(binomial(n + o, o)))) << n << " " << o;
    for (int k = 0; k < ctx->size(); ++k) {
      const auto e = exps(*ctx, k);
      EXPECT_EQ(ctx->index_of(e), k);
      EXPECT_EQ(std::accumulate(e.begin(), e.end(), 0), ctx->degree(k));
    }
    // by_degree lists every monomial once, degrees non-decreasing.
    std::vector<int> seen(ctx->size(), 0);
    int last = 0;
    for (int k : ctx->by_degree()) {
      ++seen[k];
      EXPECT_GE(ctx->degree(k), last);
      last = ctx->degree(k);
    }
    for (int s : seen) EXPECT_EQ(s, 1);
  }
  EXPECT_EQ(sk::da::make_context(4, 3), sk::da::make_context(4, 3));  // shared algebra
  EXPECT_THROW(sk::da::make_context(0, 3), sk::InputError);
  EXPECT_THROW(sk::da::make_context(20, 20), sk::InputError);  // C(40,20) monomials
}

// (1 + s)^m (1 - s)^m = (1 - s^2)^m with s = x_1 + ... + x_n; the coefficient of x^e with |e| = 2j
// is C(m, j) (-1)^j (2j)! / prod(e_i!). This is the Fateman product, checked exactly (the
// coefficients are integers below 2^53, so the tolerance is zero up to rounding of the reference).
TEST(DaProduct, FatemanAgainstMultinomialExpansion) {
  for (auto [n, m] : std::vector<std::pair<int, int>>{{4, 5}, {3, 7}, {7, 2}}) {
    const auto ctx = sk::da::make_context(2 * m, n);
    DA s(ctx, 0.0);
    for (int i = 0; i < n; ++i) s += DA::variable(ctx, i);
    const DA p = pow(1.0 + s, m) * pow(1.0 - s, m);
    for (int k = 0; k < ctx->size(); ++k) {
      const auto e = exps(*ctx, k);
      const int d = ctx->degree(k);
      double expected = 0.0;
      if (d % 2 == 0) {
        const int j = d / 2;
        double multinomial = factorial(d);
        for (int ei : e) multinomial /= factorial(ei);
        expected = binomial(m, j) * (j % 2 ? -1.0 : 1.0) * multinomial;
      }
      EXPECT_EQ(p.coefficient(e), expected) << "n=" << n << " m=" << m << " k=" << k;
    }
  }
}

TEST(DaProduct, TruncatesAboveOrder) {
  const auto ctx = sk::da::make_context(5, 2);
  const DA x = DA::variable(ctx, 0), y = DA::variable(ctx, 1);
  const DA p = pow(x, 3) * pow(y, 3);  // degree 6 > 5
  EXPECT_EQ(norm_max(p), 0.0);
  const DA q = pow(1.0 + x + y, 7);  // (1+x+y)^7 truncated: coefficient of x^a y^b = 7!/(a!b!(7-a-b)!)
  for (int a = 0; a <= 5; ++a)
    for (int b = 0; a + b <= 5; ++b) {
      const double expected = factorial(7) / (factorial(a) * factorial(b) * factorial(7 - a - b));
      EXPECT_EQ(q.coefficient(std::vector<int>{a, b}), expected);
    }
}

TEST(DaArithmetic, ConstantsCombineWithAnyAlgebra) {
  DA zero;
  EXPECT_EQ(zero.cons(), 0.0);
  EXPECT_EQ(zero.context(), nullptr);
  DA c = 2.5;
  const auto ctx = sk::da::make_context(3, 2);
  const DA x = DA::variable(ctx, 0, 1.0);
  const DA r = c * x + 1.0 - zero;  // 3.5 + 2.5 dx
  EXPECT_EQ(r.cons(), 3.5);
  EXPECT_EQ(r.coefficient(std::vector<int>{1, 0}), 2.5);
  EXPECT_EQ((c * c).context(), nullptr);
  EXPECT_EQ((c * c).cons(), 6.25);
  const auto other = sk::da::make_context(4, 2);
  EXPECT_THROW(x + DA::variable(other, 0), sk::Error);
  EXPECT_THROW(DA::variable(ctx, 2), sk::InputError);
  // Comparisons look at the constant part only.
  EXPECT_TRUE(x > 0.5);
  EXPECT_TRUE(x < r);
  EXPECT_TRUE(x == 1.0);
}

TEST(DaArithmetic, DivisionInvertsProduct) {
  const auto ctx = sk::da::make_context(8, 3);
  const DA x = DA::variable(ctx, 0, 0.3), y = DA::variable(ctx, 1, -1.2), z = DA::variable(ctx, 2);
  const DA a = 1.0 + x * y - z * z * 0.5 + pow(x, 3);
  const DA b = 2.0 + x - y * z + 0.25 * y * y;
  // (a / b) * b = a in the truncated algebra; rounding of the series reciprocal gives ~1e-15 relative.
  const DA back = (a / b) * b - a;
  EXPECT_LT(norm_max(back), 1e-13 * norm_max(a));
  EXPECT_LT(norm_max(1.0 / b * b - 1.0), 1e-13);
  EXPECT_THROW(1.0 / DA::variable(ctx, 2), sk::NumericalError);
}

TEST(DaStructure, DerivativeIdentities) {
  const auto ctx = sk::da::make_context(7, 3);
  const DA x = DA::variable(ctx, 0, 0.2), y = DA::variable(ctx, 1, 0.1), z = DA::variable(ctx, 2);
  const DA f = sin(x * y) + exp(z) * x * x - y / (2.0 + z);
  // Mixed partials commute (Schwarz); they agree on all terms of degree <= order - 2.
  const DA fxy = deriv(deriv(f, 0), 1), fyx = deriv(deriv(f, 1), 0);
  EXPECT_LT(norm_max(fxy - fyx), 1e-14 * norm_max(fxy));
  const DA fxzz = deriv(deriv(deriv(f, 0), 2), 2), fzxz = deriv(deriv(deriv(f, 2), 0), 2);
  EXPECT_LT(norm_max(fxzz - fzxz), 1e-14 * norm_max(fxzz));
  // d/dx of the antiderivative in x returns f up to degree order - 1.
  const DA back = deriv(integ(f, 0), 0) - truncate(f, ctx->order() - 1);
  EXPECT_LT(norm_max(back), 1e-15 * norm_max(f));
  // Product rule, exact up to degree order - 1.
  const DA g = cos(y) + x * z;
  const DA lhs = deriv(f * g, 1), rhs = deriv(f, 1) * g + f * deriv(g, 1);
  EXPECT_LT(norm_max(truncate(lhs - rhs, ctx->order() - 1)), 1e-14 * norm_max(lhs));
  // Closed form: d^2/dx dy of x^3 y^2 at dx = (x0 + dx): 6 x^2 y, coefficient check of the monomial.
  const auto c2 = sk::da::make_context(6, 2);
  const DA u = DA::variable(c2, 0), v = DA::variable(c2, 1);
  const DA h = deriv(deriv(pow(u, 3) * pow(v, 2), 0), 1);
  EXPECT_EQ(h.coefficient(std::vector<int>{2, 1}), 6.0);
  EXPECT_EQ(norm_sum(h), 6.0);
}

TEST(DaStructure, CoefficientsNormsPrinting) {
  const auto ctx = sk::da::make_context(3, 2);
  DA a(ctx, 1.0);
  a.set_coefficient(std::vector<int>{1, 2}, -4.0);
  a.set_coefficient(std::vector<int>{0, 1}, 0.5);
  EXPECT_EQ(a.coefficient(std::vector<int>{1, 2}), -4.0);
  EXPECT_EQ(a.coefficient(std::vector<int>{3, 1}), 0.0);  // beyond the order
  EXPECT_THROW(a.set_coefficient(std::vector<int>{3, 1}, 1.0), sk::InputError);
  EXPECT_EQ(norm_max(a), 4.0);
  EXPECT_EQ(norm_sum(a), 5.5);
  const auto by_degree = norm_by_degree(a);
  ASSERT_EQ(by_degree.size(), 4u);
  EXPECT_EQ(by_degree[0], 1.0);
  EXPECT_EQ(by_degree[1], 0.5);
  EXPECT_EQ(by_degree[2], 0.0);
  EXPECT_EQ(by_degree[3], 4.0);
  std::ostringstream os;
  os << a;
  EXPECT_NE(os.str().find("-4.0000000000000000e+00    3  1 2"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("5.0000000000000000e-01    1  0 1"), std::string::npos) << os.str();
  EXPECT_EQ(truncate(a, 1).coefficient(std::vector<int>{1, 2}), 0.0);
}

// Generic Eigen code with the DA scalar: the results must equal the same formula written out.
TEST(DaEigen, VectorAlgebra) {
  const auto ctx = sk::da::make_context(4, 3);
  sk::Vec3<DA> r;
  r << DA::variable(ctx, 0, 7000e3), DA::variable(ctx, 1, 100e3), DA::variable(ctx, 2, -50e3);
  const sk::Vec3<DA> v(DA(1.0), DA(7.5e3), DA(0.0));
  const DA rn = r.norm();
  const DA rn_manual = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  EXPECT_LT(norm_max(rn - rn_manual), 1e-15 * norm_max(rn));
  const sk::Vec3<DA> h = r.cross(v);
  EXPECT_LT(norm_max(h[2] - (r[0] * v[1] - r[1] * v[0])), 1e-6);
  const sk::Vec3<DA> a = (-3.986e14 / (rn * rn * rn)) * r;
  const sk::Vec3<DA> b = 2.0 * a - a * 0.5;
  EXPECT_LT(norm_max(b[1] - 1.5 * a[1]), 1e-18);
  const DA dot = r.dot(v);
  EXPECT_EQ(dot.cons(), 7000e3 * 1.0 + 100e3 * 7.5e3);
  // T x = 0.0 and T(1.5) in generic code.
  auto generic = [](auto x) {
    using T = decltype(x);
    T y = 0.0;
    y += T(1.5) * x;
    using std::sqrt;
    return sqrt(y * y + 1.0);
  };
  EXPECT_DOUBLE_EQ(generic(2.0), generic(DA(2.0)).cons());
  EXPECT_EQ(scalar_value(rn), rn.cons());
}

}  // namespace
