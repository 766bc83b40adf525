#include "sk/da/da.hpp"

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <sstream>

#include "sk/core/error.hpp"

namespace sk::da {
namespace {

using Series = std::vector<double>;  // univariate Taylor coefficients s_0..s_{N-1}

const ContextPtr& common_context(const DA& a, const DA& b) {
  if (a.context() && b.context() && a.context() != b.context())
    throw Error("DA operands belong to different algebras (order " + std::to_string(a.order()) +
                ", " + std::to_string(a.nvars()) + " vars vs order " + std::to_string(b.order()) +
                ", " + std::to_string(b.nvars()) + " vars)");
  return a.context() ? a.context() : b.context();
}

// r += a * b truncated at the order of the algebra (two-half kernel). For every pair of high-half
// monomials (ha, hb) whose degrees fit, the block of a at ha times the block of b at hb is a product of
// two polynomials in the low-half variables, truncated at rem = o - deg(ha) - deg(hb), added into the
// block of r at ha + hb. Within that block product, each pair of low-half monomials (la, lb) is
// visited once, and the operand whose monomial has the lower degree drives the outer loop: pairs with
// deg(la) <= deg(lb) run as "for la: for lb", the others as "for lb: for la". The inner loop then
// always spans at least the degrees from the outer monomial's up to rem minus it, instead of
// collapsing to one or two iterations when the outer monomial's degree is close to rem (half of all
// inner loops had length 1 in the 10-variable Fateman product before). It scatters into r through the
// low-half addition table (index(e_a + e_b) = base[hi_a + hi_b] + add_lo[lo_a][lo_b], a symmetric
// table, so the row of either operand serves); when the outer monomial is the low-half constant (rank
// 0) the row is the identity and the loop is a contiguous multiply-add. Two outer monomials of one
// degree are processed together (they have the same inner range) to share the loads of the inner
// operand. Zero coefficients of the outer operand are skipped.
//
// Work is restricted to monomial pairs whose degrees respect both operands' degree bounds and o, the
// highest degree of the result that is wanted (the truncation order, or less when the caller knows
// that higher terms will be dropped later, as inside Horner's scheme). Which pairs are visited, and in
// which order they reach a given coefficient of r, depends on degrees only, so a product truncated at
// o' < order gives the kept coefficients of the full product bit for bit.


// R[row_k[j]] += c_k * inner[j] for j in [jb, je), for one or two outer monomials (row == nullptr:
// the identity row of the low-half constant).
inline void scatter_one(double* __restrict R, const int* __restrict row, double c,
                        const double* __restrict inner, int jb, int je) {
  if (row == nullptr) {
    for (int j = jb; j < je; ++j) R[j] += c * inner[j];
  } else {
    for (int j = jb; j < je; ++j) R[row[j]] += c * inner[j];
  }
}

inline void scatter_two(double* __restrict R, const int* __restrict row1, double c1,
                        const int* __restrict row2, double c2, const double* __restrict inner, int jb,
                        int je) {
  for (int j = jb; j < je; ++j) {
    const double x = inner[j];
    R[row1[j]] += c1 * x;
    R[row2[j]] += c2 * x;
  }
}

// All outer monomials of low-half degree d (ranks [ob, oe)) times the inner operand over ranks
// [jb, je), two at a time.
inline void low_degree_block(const Context::Half& L, double* R, const double* outer, int ob, int oe,
                             const double* inner, int jb, int je) {
  int pending = -1;
  for (int k = ob; k < oe; ++k) {
    if (outer[k] == 0.0) continue;
    if (k == 0) {  // the low-half constant: identity row
      scatter_one(R, nullptr, outer[0], inner, jb, je);
      continue;
    }
    if (pending < 0) {
      pending = k;
      continue;
    }
    scatter_two(R, L.add.data() + L.add_offset[pending], outer[pending], L.add.data() + L.add_offset[k],
                outer[k], inner, jb, je);
    pending = -1;
  }
  if (pending >= 0)
    scatter_one(R, L.add.data() + L.add_offset[pending], outer[pending], inner, jb, je);
}

void multiply_kernel(const Context& ctx, const double* pa, int amin, int amax, const double* pb,
                     int bmin, int bmax, double* r, int o) {
  const Context::Half& L = ctx.lo();
  const Context::Half& H = ctx.hi();
  if (amin + bmin > o) return;
  // first rank of low-half degree d, 0 <= d <= order + 1
  auto low_begin = [&](int d) { return d == 0 ? 0 : L.count_upto[d - 1]; };
  for (int ha = 0; ha < H.count; ++ha) {
    const int dha = H.degree[ha];
    if (dha > amax || dha > o) break;
    const double* a_block = pa + ctx.block_base(ha);
    const int* hi_sum = H.add.data() + H.add_offset[ha];
    const int nhb = H.count_upto[std::min(o - dha, bmax)];
    for (int hb = 0; hb < nhb; ++hb) {
      const int dhb = H.degree[hb];
      const int rem = o - dha - dhb;
      const int a_lo = std::max(0, amin - dha), a_hi = std::min(rem, amax - dha);
      const int b_lo = std::max(0, bmin - dhb), b_hi = std::min(rem, bmax - dhb);
      if (a_lo > a_hi || b_lo > b_hi || a_lo + b_lo > rem) continue;
      const double* b_block = pb + ctx.block_base(hb);
      double* r_block = r + ctx.block_base(hi_sum[hb]);
      // pairs with deg(la) <= deg(lb): a drives
      for (int d = a_lo; d <= a_hi; ++d) {
        const int lb_top = std::min(b_hi, rem - d), lb_bottom = std::max(b_lo, d);
        if (lb_top < lb_bottom) continue;
        low_degree_block(L, r_block, a_block, low_begin(d), low_begin(d + 1), b_block,
                         low_begin(lb_bottom), low_begin(lb_top + 1));
      }
      // pairs with deg(la) > deg(lb): b drives
      for (int d = b_lo; d <= b_hi; ++d) {
        const int la_top = std::min(a_hi, rem - d), la_bottom = std::max(a_lo, d + 1);
        if (la_top < la_bottom) continue;
        low_degree_block(L, r_block, b_block, low_begin(d), low_begin(d + 1), a_block,
                         low_begin(la_bottom), low_begin(la_top + 1));
      }
    }
  }
}

// The same product through the full table of exponent sums (Context::pair_row), for algebras small
// enough to have one: b is first gathered into degree order so that each row is one long loop.
// The gather buffer is per thread and reused (one allocation per thread instead of one per product).
void multiply_kernel_pairs(const Context& ctx, const double* pa, int amin, int amax, const double* pb,
                           int bmin, int bmax, double* r, int o) {
  if (amin + bmin > o) return;
  const std::span<const int> order = ctx.by_degree();
  const int nb = ctx.degree_begin(std::min(o, bmax) + 1);
  thread_local std::vector<double> b_by_degree;
  if (b_by_degree.size() < std::size_t(nb)) b_by_degree.resize(nb);
  for (int m = 0; m < nb; ++m) b_by_degree[m] = pb[order[m]];
  const double* __restrict bp = b_by_degree.data();
  const int jb = ctx.degree_begin(bmin);
  for (int da = amin; da <= std::min(amax, o - bmin); ++da) {
    const int je = ctx.degree_begin(std::min(o - da, bmax) + 1);
    // Two monomials of a at a time share the loads of b and the loop overhead.
    int pending = -1;
    for (int ma = ctx.degree_begin(da); ma < ctx.degree_begin(da + 1); ++ma) {
      const int k = order[ma];
      if (pa[k] == 0.0) continue;
      if (pending < 0) {
        pending = k;
        continue;
      }
      const double c1 = pa[pending], c2 = pa[k];
      const int* __restrict row1 = ctx.pair_row(pending);
      const int* __restrict row2 = ctx.pair_row(k);
      for (int m = jb; m < je; ++m) {
        const double bm = bp[m];
        r[row1[m]] += c1 * bm;
        r[row2[m]] += c2 * bm;
      }
      pending = -1;
    }
    if (pending >= 0) {
      const double c = pa[pending];
      const int* __restrict row = ctx.pair_row(pending);
      for (int m = jb; m < je; ++m) r[row[m]] += c * bp[m];
    }
  }
}

// a * b with every term of degree > max_degree dropped (max_degree <= order); both operands belong
// to one context. The terms it keeps are summed in the same order as in the full product, so they are
// bit-identical to it. a_drives: which operand drives the outer loops (the order of summation).
DA multiply_truncated(const DA& a, const DA& b, int max_degree, bool a_drives) {
  const ContextPtr& ctx = a.context();
  DA r = DA::zeros(ctx);
  const DA& outer = a_drives ? a : b;
  const DA& inner = a_drives ? b : a;
  (ctx->has_pair_table() ? multiply_kernel_pairs : multiply_kernel)(
      *ctx, outer.coefficients().data(), outer.min_degree(), outer.max_degree(),
      inner.coefficients().data(), inner.min_degree(), inner.max_degree(),
      r.mutable_coefficients().data(), max_degree);
  const int lo = a.min_degree() + b.min_degree();
  if (lo > max_degree)
    r.set_degree_bounds(0, 0);
  else
    r.set_degree_bounds(lo, std::min(max_degree, a.max_degree() + b.max_degree()));
  return r;
}

Series series_div(const Series& x, const Series& y) {
  const std::size_t n = x.size();
  Series q(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    double s = x[k];
    for (std::size_t j = 1; j <= k; ++j) s -= y[j] * q[k - j];
    q[k] = s / y[0];
  }
  return q;
}

// s^p by J.C.P. Miller's recurrence: k s0 w_k = sum_{j=1..k} ((p+1) j - k) s_j w_{k-j}; s0 > 0.
Series series_pow(const Series& s, double p) {
  const std::size_t n = s.size();
  Series w(n, 0.0);
  w[0] = std::pow(s[0], p);
  for (std::size_t k = 1; k < n; ++k) {
    double acc = 0.0;
    for (std::size_t j = 1; j <= k; ++j) acc += ((p + 1.0) * double(j) - double(k)) * s[j] * w[k - j];
    w[k] = acc / (double(k) * s[0]);
  }
  return w;
}

// Coefficients of f with f(a0) = value and f' = g (g given to one order less).
Series antiderivative(const Series& g, double value) {
  Series f(g.size() + 1, 0.0);
  f[0] = value;
  for (std::size_t k = 1; k < f.size(); ++k) f[k] = g[k - 1] / double(k);
  return f;
}

// Quadratic q(t) = q0 + q1 t + q2 t^2 as a series of length n.
Series quadratic(std::size_t n, double q0, double q1, double q2) {
  Series s(n, 0.0);
  s[0] = q0;
  if (n > 1) s[1] = q1;
  if (n > 2) s[2] = q2;
  return s;
}

// Taylor coefficients of sin (is_sin) or cos at a0, or of sinh/cosh when hyperbolic.
Series trig_series(int n, double a0, bool is_sin, bool hyperbolic) {
  Series f(n);
  const double s = hyperbolic ? std::sinh(a0) : std::sin(a0);
  const double c = hyperbolic ? std::cosh(a0) : std::cos(a0);
  double factorial = 1.0;
  for (int k = 0; k < n; ++k) {
    if (k > 0) factorial *= k;
    const int phase = (k + (is_sin ? 0 : 1)) % 4;  // derivative cycle of sin: s, c, -s, -c
    double d;
    if (hyperbolic)
      d = (phase % 2 == 0) ? s : c;
    else
      d = phase == 0 ? s : phase == 1 ? c : phase == 2 ? -s : -c;
    f[k] = d / factorial;
  }
  return f;
}

[[noreturn]] void domain_error(const char* function, double a0) {
  throw NumericalError(std::string("DA ") + function + ": argument " + std::to_string(a0) +
                       " outside the domain of expansion");
}

}  // namespace

namespace detail {
namespace {

struct CoefficientCache {
  static constexpr std::size_t max_bytes = std::size_t(64) << 20;
  std::vector<std::pair<std::size_t, std::vector<double*>>> free_blocks;  // by block size
  std::size_t bytes = 0;
  ~CoefficientCache() {
    for (auto& [n, blocks] : free_blocks)
      for (double* p : blocks) ::operator delete(p);
  }
  std::vector<double*>& blocks_of(std::size_t n) {
    for (auto& [size, blocks] : free_blocks)
      if (size == n) return blocks;
    free_blocks.emplace_back(n, std::vector<double*>());
    return free_blocks.back().second;
  }
};

CoefficientCache& coefficient_cache() {
  thread_local CoefficientCache cache;
  return cache;
}

}  // namespace

double* allocate_coefficients(std::size_t n) {
  CoefficientCache& cache = coefficient_cache();
  std::vector<double*>& blocks = cache.blocks_of(n);
  if (!blocks.empty()) {
    double* p = blocks.back();
    blocks.pop_back();
    cache.bytes -= n * sizeof(double);
    return p;
  }
  return static_cast<double*>(::operator new(n * sizeof(double)));
}

void deallocate_coefficients(double* p, std::size_t n) noexcept {
  CoefficientCache& cache = coefficient_cache();
  if (cache.bytes + n * sizeof(double) <= CoefficientCache::max_bytes) {
    try {
      cache.blocks_of(n).push_back(p);
      cache.bytes += n * sizeof(double);
      return;
    } catch (...) {  // no room to remember the block: give it back
    }
  }
  ::operator delete(p);
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Construction and access

DA::DA(const ContextPtr& context, double constant) {
  if (!context) {
    constant_ = constant;
    return;
  }
  context_ = context;
  coeffs_.assign(context->size(), 0.0);
  coeffs_[0] = constant;
}

DA DA::zeros(const ContextPtr& context) { return DA(context, 0.0); }

DA DA::variable(const ContextPtr& context, int i, double centre) {
  if (!context) throw InputError("", 0, "context", "DA variable needs a context");
  if (i < 0 || i >= context->nvars())
    throw InputError("", 0, "variable",
                     "DA variable index " + std::to_string(i) + " outside [0, " +
                         std::to_string(context->nvars()) + ")");
  DA x(context, centre);
  std::vector<int> e(context->nvars(), 0);
  e[i] = 1;
  x.coeffs_[context->index_of(e)] = 1.0;
  x.min_deg_ = centre == 0.0 ? 1 : 0;
  x.max_deg_ = 1;
  return x;
}

void DA::adopt_context(const ContextPtr& c) {
  context_ = c;
  coeffs_.assign(c->size(), 0.0);
  coeffs_[0] = constant_;
  constant_ = 0.0;
  min_deg_ = max_deg_ = 0;
}

bool DA::is_constant_only() const {
  if (!context_) return true;
  for (std::size_t k = 1; k < coeffs_.size(); ++k)
    if (coeffs_[k] != 0.0) return false;
  return true;
}

double DA::coefficient(std::span<const int> exponents) const {
  if (!context_) {
    for (int e : exponents)
      if (e != 0) return 0.0;
    return constant_;
  }
  const int k = context_->index_of(exponents);
  return k < 0 ? 0.0 : coeffs_[k];
}

void DA::set_coefficient(std::span<const int> exponents, double value) {
  if (!context_) throw InputError("", 0, "context", "set_coefficient on a DA without context");
  const int k = context_->index_of(exponents);
  if (k < 0) throw InputError("", 0, "exponents", "monomial beyond the truncation order");
  coeffs_[k] = value;
  const int d = context_->degree(k);
  min_deg_ = std::min(min_deg_, d);
  max_deg_ = std::max(max_deg_, d);
}

// ---------------------------------------------------------------------------------------------
// Arithmetic

DA& DA::operator+=(const DA& b) {
  if (!b.context_) return *this += b.constant_;
  const ContextPtr& c = common_context(*this, b);
  if (!context_) adopt_context(c);
  double* __restrict r = coeffs_.data();
  const double* __restrict pb = b.coeffs_.data();
  const std::size_t n = coeffs_.size();
  for (std::size_t k = 0; k < n; ++k) r[k] += pb[k];
  min_deg_ = std::min(min_deg_, b.min_deg_);
  max_deg_ = std::max(max_deg_, b.max_deg_);
  return *this;
}

DA& DA::operator-=(const DA& b) {
  if (!b.context_) return *this -= b.constant_;
  const ContextPtr& c = common_context(*this, b);
  if (!context_) adopt_context(c);
  double* __restrict r = coeffs_.data();
  const double* __restrict pb = b.coeffs_.data();
  const std::size_t n = coeffs_.size();
  for (std::size_t k = 0; k < n; ++k) r[k] -= pb[k];
  min_deg_ = std::min(min_deg_, b.min_deg_);
  max_deg_ = std::max(max_deg_, b.max_deg_);
  return *this;
}

DA& DA::operator*=(const DA& b) {
  if (!b.context_) return *this *= b.constant_;
  if (!context_) {
    const double s = constant_;
    *this = b;
    return *this *= s;
  }
  *this = *this * b;
  return *this;
}

DA& DA::operator/=(const DA& b) {
  if (!b.context_) return *this /= b.constant_;
  *this = *this * reciprocal(b);
  return *this;
}

DA& DA::operator+=(double b) {
  if (!context_) {
    constant_ += b;
  } else {
    coeffs_[0] += b;
    min_deg_ = 0;
  }
  return *this;
}

DA& DA::operator-=(double b) { return *this += -b; }

DA& DA::operator*=(double b) {
  if (!context_) {
    constant_ *= b;
    return *this;
  }
  for (double& x : coeffs_) x *= b;
  return *this;
}

DA& DA::operator/=(double b) {
  if (!context_) {
    constant_ /= b;
    return *this;
  }
  for (double& x : coeffs_) x /= b;
  return *this;
}

DA operator*(const DA& a, const DA& b) {
  if (!a.context_) return b * a.constant_;
  if (!b.context_) return a * b.constant_;
  common_context(a, b);
  // The operand of lower degree drives the outer loops: a linear factor then costs one pass over
  // the other operand instead of many short inner loops.
  return multiply_truncated(a, b, a.order(), a.max_deg_ <= b.max_deg_);
}

void add_multiple(DA& y, double s, const DA& x) {
  if (!x.context()) {
    y += s * x.cons();
    return;
  }
  if (!y.context()) {
    const double c = y.cons();
    y = x * s;
    y += c;
    return;
  }
  common_context(y, x);
  double* __restrict r = y.mutable_coefficients().data();
  const double* __restrict px = x.coefficients().data();
  const std::size_t n = x.coefficients().size();
  for (std::size_t k = 0; k < n; ++k) r[k] += s * px[k];
  y.set_degree_bounds(std::min(y.min_degree(), x.min_degree()), std::max(y.max_degree(), x.max_degree()));
}

DA with_constant_part(DA a, double c) {
  if (!a.context()) return DA(c);
  a.mutable_coefficients()[0] = c;
  if (c != 0.0) a.set_degree_bounds(0, a.max_degree());
  return a;
}

DA operator+(const DA& a) { return a; }
DA operator-(DA a) { return a *= -1.0; }
DA operator+(DA a, const DA& b) { return a += b; }
DA operator-(DA a, const DA& b) { return a -= b; }
DA operator/(const DA& a, const DA& b) {
  if (!b.context()) return a / b.cons();
  return a * reciprocal(b);
}
DA operator+(DA a, double b) { return a += b; }
DA operator-(DA a, double b) { return a -= b; }
DA operator*(DA a, double b) { return a *= b; }
DA operator/(DA a, double b) { return a /= b; }
DA operator+(double a, DA b) { return b += a; }
DA operator-(double a, DA b) {
  b *= -1.0;
  return b += a;
}
DA operator*(double a, DA b) { return b *= a; }
DA operator/(double a, const DA& b) { return reciprocal(b) * a; }

// ---------------------------------------------------------------------------------------------
// Elementary functions

DA compose_univariate(const DA& a, std::span<const double> f) {
  if (!a.context()) return DA(f[0]);
  const int o = a.order();
  if (int(f.size()) != o + 1) throw Error("compose_univariate: need order + 1 Taylor coefficients");
  DA d = a;
  d.mutable_coefficients()[0] = 0.0;
  d.set_degree_bounds(std::max(1, a.min_degree()), a.max_degree());
  if (d.max_degree() < 1) return DA(a.context(), f[0]);
  // Horner: r = f_o; r = r d + f_k for k = o-1 .. 0. The partial sum of level k is multiplied by d
  // (no constant term) k more times, so only its terms of degree <= o - k can reach the result: each
  // product is truncated there. Same result bit for bit, about a third of the work at order 4.
  // The outer loops are chosen by the degree r would have untruncated (r_degree), as the plain
  // product would choose them, which keeps the order of summation.
  DA r = d * f[o];
  r += f[o - 1];
  int r_degree = d.max_degree();
  for (int k = o - 2; k >= 0; --k) {
    r = multiply_truncated(r, d, o - k, r_degree <= d.max_degree());
    r_degree = std::min(o, r_degree + d.max_degree());
    r += f[k];
  }
  return r;
}

DA reciprocal(const DA& a) {
  const double a0 = a.cons();
  if (!a.context()) return DA(1.0 / a0);
  if (a0 == 0.0) domain_error("reciprocal", a0);
  const int o = a.order();
  Series f(o + 1);
  f[0] = 1.0 / a0;
  for (int k = 1; k <= o; ++k) f[k] = -f[k - 1] / a0;
  return compose_univariate(a, f);
}

DA square(const DA& a) { return a * a; }

DA pow(const DA& a, int n) {
  if (n == 0) return DA(a.context(), 1.0);
  // Negative powers: the reciprocal first, then products. Its expansion about a0 has coefficients of
  // one sign pattern, so the products add without cancellation (1/a^n by a series of a^n would
  // cancel large alternating terms and lose digits at high order).
  if (n < 0) return pow(reciprocal(a), -n);
  DA result;
  bool have = false;
  DA base = a;
  for (unsigned m = unsigned(n);;) {
    if (m & 1u) {
      result = have ? result * base : base;
      have = true;
    }
    m >>= 1u;
    if (m == 0) break;
    base = base * base;
  }
  return result;
}

DA pow(const DA& a, double p) {
  if (p == std::floor(p) && std::abs(p) <= 1024.0) return pow(a, int(p));
  const double a0 = a.cons();
  if (!a.context()) {
    if (a0 < 0.0) domain_error("pow", a0);
    return DA(std::pow(a0, p));
  }
  if (a0 <= 0.0) domain_error("pow", a0);
  const int o = a.order();
  Series f(o + 1);
  f[0] = std::pow(a0, p);
  for (int k = 1; k <= o; ++k) f[k] = f[k - 1] * (p - k + 1) / (k * a0);
  return compose_univariate(a, f);
}

DA pow(const DA& a, const DA& p) {
  if (!p.context()) return pow(a, p.cons());
  return exp(p * log(a));
}

DA pow(double a, const DA& p) {
  if (a <= 0.0) domain_error("pow", a);
  return exp(p * std::log(a));
}

DA sqrt(const DA& a) {
  const double a0 = a.cons();
  if (a0 < 0.0 || (a0 == 0.0 && !a.is_constant_only())) domain_error("sqrt", a0);
  if (!a.context() || a0 == 0.0) return DA(a.context(), std::sqrt(a0));
  const int o = a.order();
  Series f(o + 1);
  f[0] = std::sqrt(a0);
  for (int k = 1; k <= o; ++k) f[k] = f[k - 1] * (0.5 - k + 1) / (k * a0);
  return compose_univariate(a, f);
}

DA cbrt(const DA& a) {
  const double a0 = a.cons();
  if (a0 == 0.0 && !a.is_constant_only()) domain_error("cbrt", a0);
  if (!a.context() || a0 == 0.0) return DA(a.context(), std::cbrt(a0));
  const int o = a.order();
  Series f(o + 1);
  f[0] = std::cbrt(a0);
  for (int k = 1; k <= o; ++k) f[k] = f[k - 1] * (1.0 / 3.0 - k + 1) / (k * a0);
  return compose_univariate(a, f);
}

DA exp(const DA& a) {
  const double a0 = a.cons();
  if (!a.context()) return DA(std::exp(a0));
  const int o = a.order();
  Series f(o + 1);
  f[0] = std::exp(a0);
  for (int k = 1; k <= o; ++k) f[k] = f[k - 1] / k;
  return compose_univariate(a, f);
}

DA log(const DA& a) {
  const double a0 = a.cons();
  if (a0 <= 0.0) domain_error("log", a0);
  if (!a.context()) return DA(std::log(a0));
  const int o = a.order();
  Series f(o + 1);
  f[0] = std::log(a0);
  double inv_power = 1.0;
  for (int k = 1; k <= o; ++k) {
    inv_power /= a0;
    f[k] = ((k % 2 == 1) ? 1.0 : -1.0) * inv_power / k;
  }
  return compose_univariate(a, f);
}

DA log10(const DA& a) { return log(a) / std::numbers::ln10; }

DA sin(const DA& a) {
  if (!a.context()) return DA(std::sin(a.cons()));
  return compose_univariate(a, trig_series(a.order() + 1, a.cons(), true, false));
}

DA cos(const DA& a) {
  if (!a.context()) return DA(std::cos(a.cons()));
  return compose_univariate(a, trig_series(a.order() + 1, a.cons(), false, false));
}

DA tan(const DA& a) {
  const double a0 = a.cons();
  if (std::cos(a0) == 0.0) domain_error("tan", a0);
  if (!a.context()) return DA(std::tan(a0));
  const int n = a.order() + 1;
  Series f = series_div(trig_series(n, a0, true, false), trig_series(n, a0, false, false));
  f[0] = std::tan(a0);
  return compose_univariate(a, f);
}

DA sinh(const DA& a) {
  if (!a.context()) return DA(std::sinh(a.cons()));
  return compose_univariate(a, trig_series(a.order() + 1, a.cons(), true, true));
}

DA cosh(const DA& a) {
  if (!a.context()) return DA(std::cosh(a.cons()));
  return compose_univariate(a, trig_series(a.order() + 1, a.cons(), false, true));
}

DA tanh(const DA& a) {
  const double a0 = a.cons();
  if (!a.context()) return DA(std::tanh(a0));
  const int n = a.order() + 1;
  Series f = series_div(trig_series(n, a0, true, true), trig_series(n, a0, false, true));
  f[0] = std::tanh(a0);
  return compose_univariate(a, f);
}

DA asin(const DA& a) {
  const double a0 = a.cons();
  if (!(std::abs(a0) < 1.0) && !(std::abs(a0) == 1.0 && a.is_constant_only()))
    domain_error("asin", a0);
  if (!a.context() || a.is_constant_only()) return DA(a.context(), std::asin(a0));
  // asin' = (1 - x^2)^(-1/2), expanded about a0 in t = x - a0.
  const std::size_t n = a.order();
  const Series g = series_pow(quadratic(n, 1.0 - a0 * a0, -2.0 * a0, -1.0), -0.5);
  return compose_univariate(a, antiderivative(g, std::asin(a0)));
}

DA acos(const DA& a) {
  const double a0 = a.cons();
  if (!(std::abs(a0) < 1.0) && !(std::abs(a0) == 1.0 && a.is_constant_only()))
    domain_error("acos", a0);
  if (!a.context() || a.is_constant_only()) return DA(a.context(), std::acos(a0));
  const std::size_t n = a.order();
  Series g = series_pow(quadratic(n, 1.0 - a0 * a0, -2.0 * a0, -1.0), -0.5);
  for (double& x : g) x = -x;
  return compose_univariate(a, antiderivative(g, std::acos(a0)));
}

DA atan(const DA& a) {
  const double a0 = a.cons();
  if (!a.context()) return DA(std::atan(a0));
  const std::size_t n = a.order();
  const Series g = series_div(quadratic(n, 1.0, 0.0, 0.0), quadratic(n, 1.0 + a0 * a0, 2.0 * a0, 1.0));
  return compose_univariate(a, antiderivative(g, std::atan(a0)));
}

DA atan2(const DA& y, const DA& x) {
  const double y0 = y.cons(), x0 = x.cons();
  if (!y.context() && !x.context()) return DA(std::atan2(y0, x0));
  if (y0 == 0.0 && x0 == 0.0) throw NumericalError("DA atan2: both arguments have zero constant part");
  // atan2 differs from atan(y/x) (or from -atan(x/y)) by a constant only; the better-conditioned
  // quotient gives the non-constant part and std::atan2 the quadrant.
  DA r = std::abs(x0) >= std::abs(y0) ? atan(y / x) : -atan(x / y);
  r += std::atan2(y0, x0) - r.cons();
  return r;
}

DA asinh(const DA& a) {
  const double a0 = a.cons();
  if (!a.context()) return DA(std::asinh(a0));
  const std::size_t n = a.order();
  const Series g = series_pow(quadratic(n, 1.0 + a0 * a0, 2.0 * a0, 1.0), -0.5);
  return compose_univariate(a, antiderivative(g, std::asinh(a0)));
}

DA acosh(const DA& a) {
  const double a0 = a.cons();
  if (!(a0 > 1.0) && !(a0 == 1.0 && a.is_constant_only())) domain_error("acosh", a0);
  if (!a.context() || a.is_constant_only()) return DA(a.context(), std::acosh(a0));
  const std::size_t n = a.order();
  const Series g = series_pow(quadratic(n, a0 * a0 - 1.0, 2.0 * a0, 1.0), -0.5);
  return compose_univariate(a, antiderivative(g, std::acosh(a0)));
}

DA atanh(const DA& a) {
  const double a0 = a.cons();
  if (!(std::abs(a0) < 1.0)) domain_error("atanh", a0);
  if (!a.context()) return DA(std::atanh(a0));
  const std::size_t n = a.order();
  const Series g = series_div(quadratic(n, 1.0, 0.0, 0.0), quadratic(n, 1.0 - a0 * a0, -2.0 * a0, -1.0));
  return compose_univariate(a, antiderivative(g, std::atanh(a0)));
}

DA abs(const DA& a) {
  const double a0 = a.cons();
  if (a0 > 0.0) return a;
  if (a0 < 0.0) return -a;
  if (!a.is_constant_only()) domain_error("abs", a0);
  return DA(a.context(), 0.0);
}

DA fabs(const DA& a) { return abs(a); }

DA hypot(const DA& a, const DA& b) { return sqrt(a * a + b * b); }

bool isfinite(const DA& a) {
  if (!a.context()) return std::isfinite(a.cons());
  for (double c : a.coefficients())
    if (!std::isfinite(c)) return false;
  return true;
}

bool isnan(const DA& a) {
  if (!a.context()) return std::isnan(a.cons());
  for (double c : a.coefficients())
    if (std::isnan(c)) return true;
  return false;
}

bool isinf(const DA& a) {
  if (!a.context()) return std::isinf(a.cons());
  for (double c : a.coefficients())
    if (std::isinf(c)) return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// Structure

DA truncate(const DA& a, int max_degree) {
  if (!a.context()) return a;
  DA r = a;
  const Context& ctx = *a.context();
  std::span<double> c = r.mutable_coefficients();
  for (int k = 0; k < ctx.size(); ++k)
    if (ctx.degree(k) > max_degree) c[k] = 0.0;
  const int top = std::max(0, std::min(a.max_degree(), max_degree));
  r.set_degree_bounds(std::min(a.min_degree(), top), top);
  return r;
}

DA deriv(const DA& a, int variable) {
  if (!a.context()) return DA(0.0);
  const Context& ctx = *a.context();
  if (variable < 0 || variable >= ctx.nvars())
    throw InputError("", 0, "variable", "DA derivative variable out of range");
  DA r = DA::zeros(a.context());
  std::span<double> rc = r.mutable_coefficients();
  std::span<const double> ac = a.coefficients();
  std::vector<int> e(ctx.nvars());
  for (int k = 0; k < ctx.size(); ++k) {
    const int ev = ctx.exponent(k, variable);
    if (ev == 0 || ac[k] == 0.0) continue;
    for (int v = 0; v < ctx.nvars(); ++v) e[v] = ctx.exponent(k, v);
    --e[variable];
    rc[ctx.index_of(e)] += ev * ac[k];
  }
  r.set_degree_bounds(std::max(0, a.min_degree() - 1), std::max(0, a.max_degree() - 1));
  return r;
}

DA integ(const DA& a, int variable) {
  const ContextPtr& cp = a.context();
  if (!cp) throw InputError("", 0, "context", "integ of a DA without context (variable unknown)");
  const Context& ctx = *cp;
  if (variable < 0 || variable >= ctx.nvars())
    throw InputError("", 0, "variable", "DA antiderivative variable out of range");
  DA r = DA::zeros(cp);
  std::span<double> rc = r.mutable_coefficients();
  std::span<const double> ac = a.coefficients();
  std::vector<int> e(ctx.nvars());
  for (int k = 0; k < ctx.size(); ++k) {
    if (ac[k] == 0.0 || ctx.degree(k) == ctx.order()) continue;
    for (int v = 0; v < ctx.nvars(); ++v) e[v] = ctx.exponent(k, v);
    ++e[variable];
    rc[ctx.index_of(e)] += ac[k] / e[variable];
  }
  r.set_degree_bounds(std::min(ctx.order(), a.min_degree() + 1),
                      std::min(ctx.order(), a.max_degree() + 1));
  return r;
}

double norm_max(const DA& a) {
  if (!a.context()) return std::abs(a.cons());
  double m = 0.0;
  for (double c : a.coefficients()) m = std::max(m, std::abs(c));
  return m;
}

double norm_sum(const DA& a) {
  if (!a.context()) return std::abs(a.cons());
  double s = 0.0;
  for (double c : a.coefficients()) s += std::abs(c);
  return s;
}

std::vector<double> norm_by_degree(const DA& a) {
  if (!a.context()) return {std::abs(a.cons())};
  const Context& ctx = *a.context();
  std::vector<double> m(ctx.order() + 1, 0.0);
  for (int k = 0; k < ctx.size(); ++k)
    m[ctx.degree(k)] = std::max(m[ctx.degree(k)], std::abs(a.coefficients()[k]));
  return m;
}

std::string to_string(const DA& a) {
  std::ostringstream os;
  char line[64];
  if (!a.context()) {
    std::snprintf(line, sizeof line, "%.16e", a.cons());
    os << "DA constant " << line << "\n";
    return os.str();
  }
  const Context& ctx = *a.context();
  os << "     I  COEFFICIENT              ORDER EXPONENTS\n";
  int printed = 0;
  for (int k : ctx.by_degree()) {
    const double c = a.coefficients()[k];
    if (c == 0.0) continue;
    std::snprintf(line, sizeof line, "%6d  %24.16e %4d  ", ++printed, c, ctx.degree(k));
    os << line;
    for (int v = 0; v < ctx.nvars(); ++v) os << (v ? " " : "") << ctx.exponent(k, v);
    os << "\n";
  }
  if (printed == 0) os << "     ALL COEFFICIENTS ZERO\n";
  os << "------------------------------------------------\n";
  return os.str();
}

std::ostream& operator<<(std::ostream& os, const DA& a) { return os << to_string(a); }

}  // namespace sk::da
