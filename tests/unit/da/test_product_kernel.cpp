// The DA product kernels against a naive reference product: every pair of non-zero monomials
// (i, j) with deg(i) + deg(j) <= the truncation degree, its exponents added and looked up with
// Context::index_of — nothing of the kernels' tables, block structure or fusion is used. Both kernels
// (the two-half kernel and, where the algebra has one, the full pair table) are run on the same
// operands at several (n, order), with truncation below the order, dense, sparse and zero operands,
// and operands with a zero constant part (degree bounds > 0).
//
// Tolerances. The kernels sum the products of a coefficient in another order than the reference
// (and the two-half kernel adds two products before adding them to r). Any order of summation of m
// rounded products x_k is within gamma_m * sum |x_k| of the exact sum (gamma_m = m u / (1 - m u),
// u = 2^-53; Higham 2002, "Accuracy and Stability of Numerical Algorithms", §3.1 and §4.2). The
// reference is summed in long double (64-bit significand, its own error below 2^-11 of that bound)
// and rounded once to double (at most u |sum| <= u sum |x_k|), so each coefficient is checked against
// gamma_(m+1) * sum |x_k| * (1 + 2^-10), with m its own number of products.
// With small-integer coefficients every partial sum is an integer below 2^53, so every order of
// summation is exact: those cases are asserted with exact equality.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/da/da.hpp"

namespace {

using sk::da::DA;
using sk::da::detail::multiply_with_kernel;
using sk::da::detail::ProductKernel;

struct Reference {
  std::vector<long double> value;
  std::vector<double> abs_sum;  // sum of |a_i b_j| over the products of each coefficient
  std::vector<int> terms;       // number of products of each coefficient
};

Reference naive_product(const DA& a, const DA& b, int max_degree) {
  const sk::da::Context& ctx = *a.context();
  const int n = ctx.nvars();
  Reference ref{std::vector<long double>(ctx.size(), 0.0L), std::vector<double>(ctx.size(), 0.0),
                std::vector<int>(ctx.size(), 0)};
  std::vector<int> nonzero_a, nonzero_b, e(n);
  for (int i = 0; i < ctx.size(); ++i) {
    if (a.coefficient_at(i) != 0.0) nonzero_a.push_back(i);
    if (b.coefficient_at(i) != 0.0) nonzero_b.push_back(i);
  }
  for (int i : nonzero_a) {
    const double ai = a.coefficient_at(i);
    for (int j : nonzero_b) {
      const double bj = b.coefficient_at(j);
      if (ctx.degree(i) + ctx.degree(j) > max_degree) continue;
      for (int v = 0; v < n; ++v) e[v] = ctx.exponent(i, v) + ctx.exponent(j, v);
      const int k = ctx.index_of(e);
      ref.value[k] += static_cast<long double>(ai) * static_cast<long double>(bj);
      ref.abs_sum[k] += std::abs(ai * bj);
      ++ref.terms[k];
    }
  }
  return ref;
}

// A random DA with coefficients of degrees [dmin, dmax], each non-zero with probability `density`;
// integer values in [-9, 9] when `integers`, else uniform in [-1, 1] times 10^[-3, 3].
DA random_da(const sk::da::ContextPtr& ctx, int dmin, int dmax, double density, bool integers,
             std::mt19937_64& rng) {
  DA x = DA::zeros(ctx);
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(-3.0, 3.0), coin(0.0, 1.0);
  std::uniform_int_distribution<int> small(-9, 9);
  std::span<double> c = x.mutable_coefficients();
  for (int k = 0; k < ctx->size(); ++k) {
    const int d = ctx->degree(k);
    if (d < dmin || d > dmax || coin(rng) >= density) continue;
    c[k] = integers ? double(small(rng)) : u(rng) * std::pow(10.0, scale(rng));
  }
  x.set_degree_bounds(dmin, dmax);
  return x;
}

// Every coefficient of r against the reference: exact for integer operands, else within
// gamma_m sum |a_i b_j|; coefficients above max_degree must be zero.
void expect_matches(const DA& r, const Reference& ref, int max_degree, bool exact,
                    const std::string& what) {
  const sk::da::Context& ctx = *r.context();
  constexpr double u = 0x1p-53;
  int failures = 0;
  for (int k = 0; k < ctx.size() && failures < 5; ++k) {
    const double got = r.coefficient_at(k);
    if (ctx.degree(k) > max_degree) {
      if (got != 0.0) ++failures;
      EXPECT_EQ(got, 0.0) << what << " k=" << k << " beyond the truncation degree";
      continue;
    }
    const double want = double(ref.value[k]);
    if (exact) {
      if (got != want) ++failures;
      EXPECT_EQ(got, want) << what << " k=" << k;
    } else {
      const double m = ref.terms[k] + 1;
      const double bound = m * u / (1.0 - m * u) * ref.abs_sum[k] * (1.0 + 0x1p-10);
      if (!(std::abs(got - want) <= bound)) ++failures;
      EXPECT_LE(std::abs(got - want), bound) << what << " k=" << k << " terms=" << ref.terms[k];
    }
  }
}

struct Case {
  int nvars, order;
};

// (n, order) pairs: odd and even variable counts (unequal and equal halves), one variable (empty
// high half), long and short low-half blocks.
const std::vector<Case> cases = {{1, 12}, {2, 9}, {3, 6}, {4, 5}, {5, 6}, {6, 4}, {7, 3}, {3, 11}};

TEST(DaProductKernel, RandomOperandsAgainstNaiveProduct) {
  std::mt19937_64 rng(20261217);
  for (const Case& c : cases) {
    const auto ctx = sk::da::make_context(c.order, c.nvars);
    struct Operands {
      int amin, amax, bmin, bmax;
      double density;
    };
    const int o = c.order;
    const std::vector<Operands> shapes = {
        {0, o, 0, o, 1.0},                      // dense, the product truncates
        {0, o / 2, 0, (o + 1) / 2, 1.0},        // dense, no truncation needed (Fateman-like)
        {1, o, 0, o - 1, 0.3},                  // sparse, no constant part in a
        {2, o, 1, o, 0.1},                      // very sparse, degree bounds > 0
        {0, 1, 0, o, 1.0},                      // a linear factor
        {o, o, 0, o, 0.5},                      // a of top degree only
    };
    for (const bool integers : {true, false}) {
      for (const Operands& s : shapes) {
        const DA a = random_da(ctx, s.amin, s.amax, s.density, integers, rng);
        const DA b = random_da(ctx, s.bmin, s.bmax, s.density, integers, rng);
        for (const int top : {o, o - 1, o / 2}) {
          if (top < 0) continue;
          const Reference ref = naive_product(a, b, top);
          const std::string what = "n=" + std::to_string(c.nvars) + " o=" + std::to_string(o) +
                                   " top=" + std::to_string(top) +
                                   " a in [" + std::to_string(s.amin) + "," + std::to_string(s.amax) +
                                   "] b in [" + std::to_string(s.bmin) + "," +
                                   std::to_string(s.bmax) + "]" + (integers ? " int" : " real");
          const DA r2 = multiply_with_kernel(a, b, top, ProductKernel::two_half);
          expect_matches(r2, ref, top, integers, what + " two-half");
          if (ctx->has_pair_table()) {
            const DA rp = multiply_with_kernel(a, b, top, ProductKernel::pair_table);
            expect_matches(rp, ref, top, integers, what + " pair table");
          }
          if (top == o) expect_matches(a * b, naive_product(a, b, o), o, integers, what + " a*b");
        }
      }
    }
  }
}

// Truncating a product at o' < order gives the coefficients of degree <= o' of the full product bit
// for bit (the kernels visit and fuse monomial pairs by degrees only): what makes the truncated
// Horner scheme of the elementary functions equal to the plain one.
TEST(DaProductKernel, TruncatedProductIsTheFullProductTruncated) {
  std::mt19937_64 rng(7);
  for (const Case& c : cases) {
    const auto ctx = sk::da::make_context(c.order, c.nvars);
    const DA a = random_da(ctx, 0, c.order, 0.7, false, rng);
    const DA b = random_da(ctx, 1, c.order, 0.7, false, rng);
    for (const ProductKernel kernel : {ProductKernel::two_half, ProductKernel::pair_table}) {
      if (kernel == ProductKernel::pair_table && !ctx->has_pair_table()) continue;
      const DA full = multiply_with_kernel(a, b, c.order, kernel);
      for (int top = 0; top < c.order; ++top) {
        const DA cut = multiply_with_kernel(a, b, top, kernel);
        for (int k = 0; k < ctx->size(); ++k)
          ASSERT_EQ(cut.coefficient_at(k), ctx->degree(k) <= top ? full.coefficient_at(k) : 0.0)
              << "n=" << c.nvars << " o=" << c.order << " top=" << top << " k=" << k;
      }
    }
  }
}

TEST(DaProductKernel, ZeroOperandsGiveZero) {
  for (const Case& c : cases) {
    const auto ctx = sk::da::make_context(c.order, c.nvars);
    std::mt19937_64 rng(3);
    const DA a = random_da(ctx, 0, c.order, 1.0, false, rng);
    const DA zero = DA::zeros(ctx);
    for (const ProductKernel kernel : {ProductKernel::two_half, ProductKernel::automatic}) {
      EXPECT_EQ(norm_max(multiply_with_kernel(a, zero, c.order, kernel)), 0.0);
      EXPECT_EQ(norm_max(multiply_with_kernel(zero, a, c.order, kernel)), 0.0);
    }
  }
  const auto ctx = sk::da::make_context(4, 3);
  const auto other = sk::da::make_context(4, 2);
  EXPECT_THROW(multiply_with_kernel(DA::variable(ctx, 0), DA::variable(other, 0), 4,
                                    ProductKernel::automatic),
               sk::Error);
}

// The algebras of the Fateman benchmark use the two-half kernel (no pair table): one of them at full
// size, (1 + s)^5 (1 - s)^5 in 10 variables at order 10, against the multinomial expansion of
// (1 - s^2)^5 (integers below 2^53: exact), and a random sparse product in 9 variables at order 9
// against the naive product.
TEST(DaProductKernel, LargeAlgebrasUseTheTwoHalfKernel) {
  {
    const auto ctx = sk::da::make_context(10, 10);
    ASSERT_FALSE(ctx->has_pair_table());
    DA s(ctx, 0.0);
    for (int i = 0; i < 10; ++i) s += DA::variable(ctx, i);
    const DA p = pow(1.0 + s, 5) * pow(1.0 - s, 5);
    const double binom5[] = {1, 5, 10, 10, 5, 1};
    std::vector<double> fact(11, 1.0);
    for (int i = 1; i <= 10; ++i) fact[i] = fact[i - 1] * i;
    for (int k = 0; k < ctx->size(); ++k) {
      const int d = ctx->degree(k);
      double expected = 0.0;
      if (d % 2 == 0) {
        expected = binom5[d / 2] * (d / 2 % 2 ? -1.0 : 1.0) * fact[d];
        for (int v = 0; v < 10; ++v) expected /= fact[ctx->exponent(k, v)];
      }
      ASSERT_EQ(p.coefficient_at(k), expected) << "k=" << k;
    }
  }
  {
    const auto ctx = sk::da::make_context(9, 9);
    ASSERT_FALSE(ctx->has_pair_table());
    std::mt19937_64 rng(11);
    const DA a = random_da(ctx, 0, 9, 0.02, false, rng);
    const DA b = random_da(ctx, 0, 9, 0.02, false, rng);
    expect_matches(a * b, naive_product(a, b, 9), 9, false, "n=9 o=9 sparse");
  }
}

// Horner's scheme with the naive product, for the functions built on compose_univariate.
DA naive_horner(const DA& a, const std::vector<double>& f) {
  const sk::da::ContextPtr& ctx = a.context();
  DA d = a;
  d.mutable_coefficients()[0] = 0.0;
  d.set_degree_bounds(0, a.max_degree());
  DA r(ctx, f.back());
  for (int k = int(f.size()) - 2; k >= 0; --k) {
    const Reference p = naive_product(r, d, ctx->order());
    DA next = DA::zeros(ctx);
    for (int i = 0; i < ctx->size(); ++i) next.mutable_coefficients()[i] = double(p.value[i]);
    next.set_degree_bounds(0, ctx->order());
    r = next + f[k];
  }
  return r;
}

double max_difference(const DA& x, const DA& y) { return norm_max(x - y); }

// reciprocal, pow(a, -n), division, exp, sin and log through the kernels against the same Taylor
// coefficients composed with the naive product (relative to the result's largest coefficient;
// 1e-13: the reorderings of up to a few hundred products per coefficient, each ~1e-16, in a chain of
// order-many products). pow(a, -3) against the naive cube of the naive reciprocal. In 3 variables at
// order 8 (pair table, dense operands) and in 9 variables at order 9 (two-half kernel; the argument
// depends on variables 0, 5 and 8 only, in both halves, to keep the naive product affordable).
TEST(DaProductKernel, FunctionsAgreeWithTheNaiveProduct) {
  std::mt19937_64 rng(5);
  for (const Case& c : std::vector<Case>{{3, 8}, {9, 9}}) {
    const auto ctx = sk::da::make_context(c.order, c.nvars);
    ASSERT_EQ(ctx->has_pair_table(), c.nvars == 3);
    DA a(ctx, 1.3);
    if (c.nvars == 3) {
      a += random_da(ctx, 1, c.order, 0.5, false, rng) * 1e-3;
    } else {
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      const DA x = DA::variable(ctx, 0), y = DA::variable(ctx, 5), z = DA::variable(ctx, 8);
      a += u(rng) * x + u(rng) * y + u(rng) * z + u(rng) * x * y + u(rng) * z * z * x + u(rng) * y * y;
    }
    const int o = c.order;
    std::vector<double> inv(o + 1), ex(o + 1), lg(o + 1);
    const double a0 = a.cons();
    inv[0] = 1.0 / a0;
    ex[0] = std::exp(a0);
    lg[0] = std::log(a0);
    double p = 1.0;
    for (int k = 1; k <= o; ++k) {
      inv[k] = -inv[k - 1] / a0;
      ex[k] = ex[k - 1] / k;
      p /= a0;
      lg[k] = (k % 2 ? 1.0 : -1.0) * p / k;
    }
    const DA rec_ref = naive_horner(a, inv);
    const DA rec = reciprocal(a);
    EXPECT_LE(max_difference(rec, rec_ref), 1e-13 * norm_max(rec_ref)) << c.nvars;
    EXPECT_LE(max_difference(exp(a), naive_horner(a, ex)), 1e-13 * norm_max(exp(a))) << c.nvars;
    EXPECT_LE(max_difference(log(a), naive_horner(a, lg)), 1e-13 * norm_max(log(a))) << c.nvars;
    // pow(a, -3) = (1/a)^3
    DA sq = DA::zeros(ctx), cube = DA::zeros(ctx);
    const Reference r2 = naive_product(rec_ref, rec_ref, o);
    for (int i = 0; i < ctx->size(); ++i) sq.mutable_coefficients()[i] = double(r2.value[i]);
    sq.set_degree_bounds(0, o);
    const Reference r3 = naive_product(sq, rec_ref, o);
    for (int i = 0; i < ctx->size(); ++i) cube.mutable_coefficients()[i] = double(r3.value[i]);
    const DA pw = pow(a, -3);
    EXPECT_LE(max_difference(pw, cube), 1e-13 * norm_max(cube)) << c.nvars;
    // division: b / a = b * (1/a)
    const DA b = c.nvars == 3 ? random_da(ctx, 0, o, 0.5, false, rng) : a * a - 0.5;
    const Reference q = naive_product(b, rec_ref, o);
    DA quotient = DA::zeros(ctx);
    for (int i = 0; i < ctx->size(); ++i) quotient.mutable_coefficients()[i] = double(q.value[i]);
    EXPECT_LE(max_difference(b / a, quotient), 1e-13 * norm_max(quotient)) << c.nvars;
    // sin(a) from its Taylor coefficients about a0
    std::vector<double> sn(o + 1);
    double fact = 1.0;
    for (int k = 0; k <= o; ++k) {
      if (k > 0) fact *= k;
      const double deriv[] = {std::sin(a0), std::cos(a0), -std::sin(a0), -std::cos(a0)};
      sn[k] = deriv[k % 4] / fact;
    }
    EXPECT_LE(max_difference(sin(a), naive_horner(a, sn)), 1e-13 * norm_max(sin(a))) << c.nvars;
  }
}

}  // namespace
