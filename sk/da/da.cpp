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

// r += a * b truncated at the order of the algebra (two-half kernel). Every coefficient index is
// base[high-half part] + rank[low-half part], so the product splits into products of blocks: the
// block of a at the high-half monomial ha times the block of b at hb is a product of two polynomials
// in the low-half variables, truncated at rem = o - deg(ha) - deg(hb), added into the block of r at
// h = ha + hb. The kernel visits the blocks of r one at a time (Context::hi_pairs(h) lists the
// pairs (ha, hb) adding up to h) and keeps them hot in cache.
//
// Within a block product each pair of low-half monomials (la, lb) is visited once, and the operand
// whose monomial has the lower degree drives the outer loop: pairs with deg(la) <= deg(lb) run as
// "for la: for lb", the others as "for lb: for la". The inner loop then spans at least the degrees
// from the outer monomial's up to rem minus it (with a fixed outer operand, half of the inner loops
// of the 10-variable Fateman product had one iteration). It scatters into r through the low-half
// addition table (index(e_a + e_b) = base[h] + add_lo[lo_a][lo_b]; the table is symmetric, so the row
// of either operand serves); for the low-half constant (rank 0) the row is the identity and the loop
// is a contiguous multiply-add.
//
// The scatter loop is bound by memory accesses (a row index, a load and a store of r per
// multiply-add), so work is fused where it shares them: up to four pairs (ha, hb), (ha', hb'), ...
// with the same sum and the same degrees have the same low-half ranges and add into the same
// coefficients of r: r[row[j]] += (a[la] b[j] + a'[la] b'[j]) + (...) costs one index, one load and
// one store for up to four products; and two outer monomials of one degree share the loads of the
// inner operands. An outer monomial is skipped only when its coefficients in all fused pairs are zero
// (multiplying by a zero adds a zero: with finite operands the result is the same).
//
// Work is restricted to monomial pairs whose degrees respect both operands' degree bounds and o, the
// highest degree of the result that is wanted (the truncation order, or less when the caller knows
// that higher terms will be dropped later, as inside Horner's scheme). Which pairs are visited, how
// they are fused and in which order they reach a given coefficient of r depends on degrees only, so
// a product truncated at o' < order gives the kept coefficients of the full product bit for bit.
// The order of summation differs from the textbook order: every coefficient is the same sum of
// products, rounded in another order (tests/unit/da/test_product_kernel.cpp bounds the difference).

// One fused group of M block pairs: outer operand blocks o[0..M) and inner operand blocks i[0..M).
template <int M>
struct BlockGroup {
  const double* o[M];
  const double* i[M];
};

// sum over the group of c[m] x[m][j], added pairwise
template <int M>
inline double fused(const double* c, const double* const* x, int j) {
  if constexpr (M == 1)
    return c[0] * x[0][j];
  else if constexpr (M == 2)
    return c[0] * x[0][j] + c[1] * x[1][j];
  else
    return (c[0] * x[0][j] + c[1] * x[1][j]) + (c[2] * x[2][j] + c[3] * x[3][j]);
}

template <int M>
inline void scatter_one(double* __restrict R, const int* __restrict row, const double* c,
                        const double* const* x, int jb, int je) {
  double cc[M];
  const double* xx[M];
  for (int m = 0; m < M; ++m) {
    cc[m] = c[m];
    xx[m] = x[m];
  }
  if (row == nullptr) {
    for (int j = jb; j < je; ++j) R[j] += fused<M>(cc, xx, j);
  } else {
    for (int j = jb; j < je; ++j) R[row[j]] += fused<M>(cc, xx, j);
  }
}

template <int M>
inline void scatter_two(double* __restrict R, const int* __restrict row, const double* c,
                        const int* __restrict rowp, const double* cp, const double* const* x, int jb,
                        int je) {
  double cc[M], ccp[M];
  const double* xx[M];
  for (int m = 0; m < M; ++m) {
    cc[m] = c[m];
    ccp[m] = cp[m];
    xx[m] = x[m];
  }
  for (int j = jb; j < je; ++j) {
    const double f = fused<M>(cc, xx, j), fp = fused<M>(ccp, xx, j);
    R[row[j]] += f;
    R[rowp[j]] += fp;
  }
}

// The outer monomials of one low-half degree (ranks [ob, oe)) times the inner operand over ranks
// [jb, je), two outer monomials at a time.
template <int M>
inline void low_degree_block(const Context::Half& L, double* R, const double* const* outer, int ob,
                             int oe, const double* const* inner, int jb, int je) {
  int pending = -1;
  double cp[M] = {};
  for (int k = ob; k < oe; ++k) {
    double c[M];
    bool any = false;
    for (int m = 0; m < M; ++m) {
      c[m] = outer[m][k];
      any = any || c[m] != 0.0;
    }
    if (!any) continue;
    if (k == 0) {  // the low-half constant: identity row
      scatter_one<M>(R, nullptr, c, inner, jb, je);
      continue;
    }
    if (pending < 0) {
      pending = k;
      for (int m = 0; m < M; ++m) cp[m] = c[m];
      continue;
    }
    scatter_two<M>(R, L.add.data() + L.add_offset[pending], cp, L.add.data() + L.add_offset[k], c,
                   inner, jb, je);
    pending = -1;
  }
  if (pending >= 0) scatter_one<M>(R, L.add.data() + L.add_offset[pending], cp, inner, jb, je);
}

// a-blocks times b-blocks of a group into R; low-half degree ranges [a_lo, a_hi] and [b_lo, b_hi]
// (the same for every pair of a group), truncated at degree sum rem.
template <int M>
inline void block_product(const Context::Half& L, double* R, const BlockGroup<M>& g, int a_lo,
                          int a_hi, int b_lo, int b_hi, int rem) {
  auto low_begin = [&](int d) { return d == 0 ? 0 : L.count_upto[d - 1]; };  // 0 <= d <= order+1
  // pairs with deg(la) <= deg(lb): a drives
  for (int d = a_lo; d <= a_hi; ++d) {
    const int top = std::min(b_hi, rem - d), bottom = std::max(b_lo, d);
    if (top < bottom) continue;
    low_degree_block<M>(L, R, g.o, low_begin(d), low_begin(d + 1), g.i, low_begin(bottom),
                        low_begin(top + 1));
  }
  // pairs with deg(la) > deg(lb): b drives
  for (int d = b_lo; d <= b_hi; ++d) {
    const int top = std::min(a_hi, rem - d), bottom = std::max(a_lo, d + 1);
    if (top < bottom) continue;
    low_degree_block<M>(L, R, g.i, low_begin(d), low_begin(d + 1), g.o, low_begin(bottom),
                        low_begin(top + 1));
  }
}

template <int M>
inline void group_product(const Context& ctx, const Context::HiPair* pairs, const double* pa,
                          const double* pb, double* R, int a_lo, int a_hi, int b_lo, int b_hi,
                          int rem) {
  BlockGroup<M> g;
  for (int m = 0; m < M; ++m) {
    g.o[m] = pa + ctx.block_base(pairs[m].a);
    g.i[m] = pb + ctx.block_base(pairs[m].b);
  }
  block_product<M>(ctx.lo(), R, g, a_lo, a_hi, b_lo, b_hi, rem);
}

void multiply_kernel(const Context& ctx, const double* pa, int amin, int amax, const double* pb,
                     int bmin, int bmax, double* r, int o) {
  const Context::Half& H = ctx.hi();
  if (amin + bmin > o) return;
  for (int h = 0; h < H.count; ++h) {
    const int dh = H.degree[h];
    if (dh > o || dh > amax + bmax) break;  // high-half monomials are sorted by degree
    double* R = r + ctx.block_base(h);
    const std::span<const Context::HiPair> pairs = ctx.hi_pairs(h);
    const std::size_t n = pairs.size();
    for (std::size_t p = 0; p < n;) {
      const int dha = H.degree[pairs[p].a];
      std::size_t q = p + 1;
      while (q < n && H.degree[pairs[q].a] == dha) ++q;
      const int dhb = dh - dha;
      const int rem = o - dh;
      const int a_lo = std::max(0, amin - dha), a_hi = std::min(rem, amax - dha);
      const int b_lo = std::max(0, bmin - dhb), b_hi = std::min(rem, bmax - dhb);
      if (a_lo <= a_hi && b_lo <= b_hi && a_lo + b_lo <= rem) {
        // the pairs of this degree in groups of 4, then 2, then 1
        std::size_t s = p;
        for (; s + 4 <= q; s += 4)
          group_product<4>(ctx, &pairs[s], pa, pb, R, a_lo, a_hi, b_lo, b_hi, rem);
        for (; s + 2 <= q; s += 2)
          group_product<2>(ctx, &pairs[s], pa, pb, R, a_lo, a_hi, b_lo, b_hi, rem);
        if (s < q) group_product<1>(ctx, &pairs[s], pa, pb, R, a_lo, a_hi, b_lo, b_hi, rem);
      }
      p = q;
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
// bit-identical to it. a_drives: which operand is passed first to the kernel (the order of summation).
DA multiply_truncated(const DA& a, const DA& b, int max_degree, bool a_drives,
                      detail::ProductKernel kernel = detail::ProductKernel::automatic) {
  const ContextPtr& ctx = a.context();
  DA r = DA::zeros(ctx);
  const DA& outer = a_drives ? a : b;
  const DA& inner = a_drives ? b : a;
  const bool pairs = kernel == detail::ProductKernel::automatic
                         ? ctx->has_pair_table()
                         : kernel == detail::ProductKernel::pair_table;
  (pairs ? multiply_kernel_pairs : multiply_kernel)(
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

DA detail::multiply_with_kernel(const DA& a, const DA& b, int max_degree, ProductKernel kernel) {
  if (!a.context() || !b.context() || a.context() != b.context())
    throw Error("multiply_with_kernel: both operands must belong to one algebra");
  if (max_degree < 0 || max_degree > a.order())
    throw Error("multiply_with_kernel: max_degree outside [0, order]");
  if (kernel == ProductKernel::pair_table && !a.context()->has_pair_table())
    throw Error("multiply_with_kernel: this algebra has no pair table");
  return multiply_truncated(a, b, max_degree, a.max_degree() <= b.max_degree(), kernel);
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
