// Differential algebra (DA): truncated multivariate Taylor polynomials with double coefficients, the
// arithmetic of Berz ("Modern Map Methods in Particle Beam Physics", 1999, ch. 2) as implemented in
// DACE (Massari, Wittig et al.). A DA number is the Taylor expansion of a quantity in the deviations of
// the DA variables; every operation is exact up to the truncation order. Used for high-order flow maps
// and the polynomial control laws of Carcano 2022 (§2.2.3, eqs. 2.57-2.62).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <iosfwd>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sk/da/context.hpp"

namespace sk::da {

namespace detail {
// Coefficient buffers are recycled through a small per-thread cache of freed blocks (bounded to
// 64 MiB per thread, released at thread exit). DA arithmetic creates many short-lived temporaries of
// identical size; without the cache, glibc returns the heap top to the kernel and takes it back
// again on every few operations, which doubled the cost of a flow expansion (page faults). The
// cache holds memory only: it changes no result, and each thread has its own.
double* allocate_coefficients(std::size_t n);
void deallocate_coefficients(double* p, std::size_t n) noexcept;

template <class T>
struct CoefficientAllocator {
  using value_type = T;
  CoefficientAllocator() = default;
  template <class U>
  CoefficientAllocator(const CoefficientAllocator<U>&) {}  // NOLINT: allocator rebinding
  T* allocate(std::size_t n) { return allocate_coefficients(n); }
  void deallocate(T* p, std::size_t n) noexcept { deallocate_coefficients(p, n); }
  friend bool operator==(const CoefficientAllocator&, const CoefficientAllocator&) { return true; }
};
}  // namespace detail

// A truncated Taylor polynomial. A default-constructed DA, or one built from a double, is a pure
// constant that belongs to no algebra yet; it combines with a DA of any context (so generic code can
// write T x = 0.0 or T(1.5)). Two non-constant operands must share one Context.
//
// Comparisons (<, <=, ==, ...) compare the constant parts only, as in DACE: they let templated code
// take branches (step control, shadow tests) on the expansion point, never on the polynomial.
class DA {
 public:
  DA() = default;
  DA(double constant) : constant_(constant) {}  // NOLINT(google-explicit-constructor): see above
  DA(const ContextPtr& context, double constant);  // constant held inside an algebra

  // The i-th DA variable (0-based) of the algebra, centred at `centre`: centre + dx_i.
  static DA variable(const ContextPtr& context, int i, double centre = 0.0);

  const ContextPtr& context() const { return context_; }  // null for a pure constant
  bool is_constant_only() const;  // true when every non-constant coefficient is zero
  double cons() const { return context_ ? coeffs_[0] : constant_; }
  int order() const { return context_ ? context_->order() : 0; }
  int nvars() const { return context_ ? context_->nvars() : 0; }

  // Coefficient of the monomial with these exponents (nvars entries); 0 for a monomial beyond the
  // truncation order or for any non-constant monomial of a pure constant.
  double coefficient(std::span<const int> exponents) const;
  void set_coefficient(std::span<const int> exponents, double value);  // needs a context
  // Raw access in the layout of the Context (index k <-> Context::exponent(k, .)).
  double coefficient_at(int k) const { return context_ ? coeffs_[k] : (k == 0 ? constant_ : 0.0); }
  std::span<const double> coefficients() const { return coeffs_; }

  // Bounds on the degrees that may hold non-zero coefficients (conservative; used to skip work).
  int min_degree() const { return context_ ? min_deg_ : 0; }
  int max_degree() const { return context_ ? max_deg_ : 0; }

  DA& operator+=(const DA& b);
  DA& operator-=(const DA& b);
  DA& operator*=(const DA& b);
  DA& operator/=(const DA& b);
  DA& operator+=(double b);
  DA& operator-=(double b);
  DA& operator*=(double b);
  DA& operator/=(double b);

  // Internal construction used by the algorithms in this module: a zero of the given context with
  // writable coefficients and degree bounds.
  static DA zeros(const ContextPtr& context);
  std::span<double> mutable_coefficients() { return coeffs_; }
  void set_degree_bounds(int min_degree, int max_degree) {
    min_deg_ = min_degree;
    max_deg_ = max_degree;
  }

 private:
  ContextPtr context_;
  // context_->size() entries when context_ is set, else empty
  std::vector<double, detail::CoefficientAllocator<double>> coeffs_;
  double constant_ = 0.0;       // the value of a pure constant (context_ null)
  int min_deg_ = 0, max_deg_ = 0;

  void adopt_context(const ContextPtr& c);  // turns a pure constant into a member of algebra c
  friend DA operator*(const DA& a, const DA& b);
};

namespace detail {
// The two product kernels of da.cpp. a * b picks one by the algebra (the full pair table when the
// Context has one, else the two-half kernel); tests call both on the same operands.
enum class ProductKernel { automatic, two_half, pair_table };
// a * b truncated at max_degree (<= order) through the chosen kernel; pair_table needs
// Context::has_pair_table(). Both operands must belong to one context.
DA multiply_with_kernel(const DA& a, const DA& b, int max_degree, ProductKernel kernel);
}  // namespace detail

DA operator+(const DA& a);
DA operator-(DA a);
DA operator+(DA a, const DA& b);
DA operator-(DA a, const DA& b);
DA operator*(const DA& a, const DA& b);
DA operator/(const DA& a, const DA& b);
DA operator+(DA a, double b);
DA operator-(DA a, double b);
DA operator*(DA a, double b);
DA operator/(DA a, double b);
DA operator+(double a, DA b);
DA operator-(double a, DA b);
DA operator*(double a, DA b);
DA operator/(double a, const DA& b);

inline bool operator==(const DA& a, const DA& b) { return a.cons() == b.cons(); }
inline bool operator!=(const DA& a, const DA& b) { return a.cons() != b.cons(); }
inline bool operator<(const DA& a, const DA& b) { return a.cons() < b.cons(); }
inline bool operator<=(const DA& a, const DA& b) { return a.cons() <= b.cons(); }
inline bool operator>(const DA& a, const DA& b) { return a.cons() > b.cons(); }
inline bool operator>=(const DA& a, const DA& b) { return a.cons() >= b.cons(); }
inline bool operator==(const DA& a, double b) { return a.cons() == b; }
inline bool operator!=(const DA& a, double b) { return a.cons() != b; }
inline bool operator<(const DA& a, double b) { return a.cons() < b; }
inline bool operator<=(const DA& a, double b) { return a.cons() <= b; }
inline bool operator>(const DA& a, double b) { return a.cons() > b; }
inline bool operator>=(const DA& a, double b) { return a.cons() >= b; }
inline bool operator==(double a, const DA& b) { return a == b.cons(); }
inline bool operator!=(double a, const DA& b) { return a != b.cons(); }
inline bool operator<(double a, const DA& b) { return a < b.cons(); }
inline bool operator<=(double a, const DA& b) { return a <= b.cons(); }
inline bool operator>(double a, const DA& b) { return a > b.cons(); }
inline bool operator>=(double a, const DA& b) { return a >= b.cons(); }

// y += s x in one pass over the coefficients (no temporary); the same roundings as y += s * x. The
// Runge-Kutta stage sums use it through the customisation point of sk/dynamics/scalar_value.hpp.
void add_multiple(DA& y, double s, const DA& x);

// a with its constant part replaced by c (the other coefficients unchanged).
DA with_constant_part(DA a, double c);

// Constant part; the double overloads make generic code uniform.
inline double cons(const DA& a) { return a.cons(); }
inline double cons(double a) { return a; }
// The customisation point of sk/dynamics/scalar_value.hpp, found by argument-dependent lookup.
inline double scalar_value(const DA& a) { return a.cons(); }

// Elementary functions. Each expands f about the constant part a0 of its argument,
// f(a0 + d) = sum_k f^(k)(a0)/k! d^k, with d = a - a0 nilpotent. Outside the domain (sqrt of a
// negative number, log of a non-positive one, asin of |a0| > 1, ...) or at a point where f is not
// differentiable but the argument is not a pure constant, they throw sk::NumericalError.
DA sqrt(const DA& a);
DA cbrt(const DA& a);
DA pow(const DA& a, int n);     // exact repeated squaring; negative n through the reciprocal
DA pow(const DA& a, double p);  // a0 > 0 unless p is an integer
DA pow(const DA& a, const DA& p);
DA pow(double a, const DA& p);
DA exp(const DA& a);
DA log(const DA& a);
DA log10(const DA& a);
DA sin(const DA& a);
DA cos(const DA& a);
DA tan(const DA& a);
DA asin(const DA& a);
DA acos(const DA& a);
DA atan(const DA& a);
DA atan2(const DA& y, const DA& x);  // constant part = std::atan2(y0, x0); throws at (0, 0)
DA sinh(const DA& a);
DA cosh(const DA& a);
DA tanh(const DA& a);
DA asinh(const DA& a);
DA acosh(const DA& a);
DA atanh(const DA& a);
DA abs(const DA& a);  // sign of the constant part times a; throws at a0 == 0 for a non-constant a
DA fabs(const DA& a);
DA hypot(const DA& a, const DA& b);
DA square(const DA& a);
DA reciprocal(const DA& a);  // 1 / a
bool isfinite(const DA& a);  // all coefficients finite
bool isnan(const DA& a);     // any coefficient NaN
bool isinf(const DA& a);

// Structure of the polynomial.
DA truncate(const DA& a, int max_degree);  // drops all terms of degree > max_degree
DA deriv(const DA& a, int variable);       // d/dx_i (the top-order terms of the result are lost)
DA integ(const DA& a, int variable);       // antiderivative in x_i with zero constant of integration
double norm_max(const DA& a);              // largest |coefficient|
double norm_sum(const DA& a);              // sum of |coefficient|
std::vector<double> norm_by_degree(const DA& a);  // largest |coefficient| of each degree 0..order

// Readable printing: one monomial per line sorted by degree ("I  COEFFICIENT  ORDER EXPONENTS"),
// as DACE prints; zero coefficients are omitted.
std::string to_string(const DA& a);
std::ostream& operator<<(std::ostream& os, const DA& a);

// f(a0 + d) from the Taylor coefficients f[k] = f^(k)(a0)/k!, k = 0..order (Horner in d).
DA compose_univariate(const DA& a, std::span<const double> taylor);

}  // namespace sk::da

namespace Eigen {

template <>
struct NumTraits<sk::da::DA> : NumTraits<double> {
  using Real = sk::da::DA;
  using NonInteger = sk::da::DA;
  using Nested = sk::da::DA;
  using Literal = sk::da::DA;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 20,
    MulCost = 100
  };
};

template <typename BinaryOp>
struct ScalarBinaryOpTraits<sk::da::DA, double, BinaryOp> {
  using ReturnType = sk::da::DA;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, sk::da::DA, BinaryOp> {
  using ReturnType = sk::da::DA;
};

}  // namespace Eigen
