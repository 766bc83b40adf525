// Spherical-harmonic gravity: potential, acceleration and its gradient ∂a/∂r in the body-fixed
// frame, from fully normalised coefficients to any degree. Cunningham's (1970) Cartesian V/W
// recursion (Montenbruck & Gill, Satellite Orbits, §3.2.4–3.2.5, Eqs. 3.29–3.33) in normalised
// form.
//
// Why this form: the V̄_nm, W̄_nm are computed from x, y, z without angles, so there is no
// singularity on the polar axis; the normalised column recursion is stable far beyond degree 70
// (values stay O(sqrt(2n+1) (R/r)^(n+1))). Derivatives of the exterior solid harmonics are again
// solid harmonics of one degree higher (M&G 3.33), so the acceleration and gradient are fixed
// linear combinations of V̄_{n+1,·} and V̄_{n+2,·}; those combination coefficients are precomputed
// once per field and an evaluation is one recursion sweep plus dot products (no trigonometry, no
// square root but 1/r).
#pragma once

#include <array>
#include <type_traits>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/core/types.hpp"
#include "sk/env/gravity_model.hpp"

namespace sk {

class SphericalHarmonicGravity {
 public:
  // The field truncated to (degree, order); 0 ≤ order ≤ degree ≤ model.max_degree.
  SphericalHarmonicGravity(const GravityModel& model, int degree, int order);

  // Total acceleration (m/s²) at r_body_fixed (m), including the central term −GM r/r³.
  // T = double or sk::da::DA (only +, −, ×, ÷, sqrt are used; no branch on T values).
  template <class T>
  Vec3<T> acceleration(const Vec3<T>& r_body_fixed) const {
    return sum_acceleration(r_body_fixed, true);
  }
  // The same without the central term: the perturbation by the non-spherical field alone.
  template <class T>
  Vec3<T> perturbation_acceleration(const Vec3<T>& r_body_fixed) const {
    return sum_acceleration(r_body_fixed, false);
  }
  // Gravitational potential U (m²/s², positive convention, a = ∇U), central term included.
  template <class T>
  T potential(const Vec3<T>& r_body_fixed) const;

  // Total acceleration and, when gradient != nullptr, ∂a/∂r (1/s², symmetric, trace 0 outside the
  // body). Throws NumericalError for a non-finite or zero position. Also takes Eigen expressions.
  Vec3d acceleration(const Vec3d& r_body_fixed, Mat3d* gradient = nullptr) const;

  double gm() const { return gm_; }
  double radius() const { return radius_; }
  int degree() const { return degree_; }
  int order() const { return order_; }

 private:
  // One (n, m) entry of the column recursion V̄_nm = a zs V̄_{n−1,m} − b ρ V̄_{n−2,m} with K
  // harmonic series evaluated on it: Σ c[k] V̄_nm + s[k] W̄_nm.
  template <int K>
  struct Term {
    double a, b;
    std::array<double, K> c, s;
  };
  template <int K>
  struct Table {
    int degree = 0, order = 0;   // highest n and m swept
    std::vector<Term<K>> terms;  // column by column: m = 0..order, n = m..degree
  };

  // inv_r2, inv_r (when given) receive 1/r² and 1/r as computed for the recursion, so that the
  // central term need not compute them again (3 products and two series in DA).
  template <int K, class T>
  std::array<T, K> sweep(const Table<K>& table, const Vec3<T>& r, T* inv_r2_out = nullptr,
                         T* inv_r_out = nullptr) const;
  // s += c x; for the DA type in one pass (its add_multiple, found by argument-dependent lookup)
  // rather than through a scaled temporary. The same roundings either way.
  template <class T>
  static void add_scaled(T& s, double c, const T& x) {
    if constexpr (std::is_same_v<T, double>)
      s += c * x;
    else
      add_multiple(s, c, x);
  }
  template <class T>
  Vec3<T> sum_acceleration(const Vec3<T>& r, bool with_central) const;

  double gm_, radius_, central_gm_;  // central_gm_ = GM C̄_00
  int degree_, order_;
  std::vector<double> sectoral_;  // V̄_mm = sectoral_[m] (xs V̄ − ys W̄)_{m−1,m−1}
  Table<1> potential_;            // GM/R · (C̄, S̄), degree ≤ N
  Table<3> first_;   // GM/R² · R∂/∂(x,y,z) of the non-central series, degree ≤ N+1
  Table<9> second_;  // first_ (3) then R²∂²/∂xx,xy,xz,yy,yz,zz × GM/R³, degree ≤ N+2
};

// ----- template definitions ----------------------------------------------------------------------

template <int K, class T>
std::array<T, K> SphericalHarmonicGravity::sweep(const Table<K>& table, const Vec3<T>& r, T* inv_r2_out,
                                                 T* inv_r_out) const {
  using std::sqrt;
  const T& x = r(0);
  const T& y = r(1);
  const T& z = r(2);
  const T r2 = x * x + y * y + z * z;
  const T inv_r2 = 1.0 / r2;
  const T xs = (radius_ * x) * inv_r2;  // R x / r²
  const T ys = (radius_ * y) * inv_r2;
  const T zs = (radius_ * z) * inv_r2;
  const T rho = (radius_ * radius_) * inv_r2;
  const T zero = 0.0 * x;

  std::array<T, K> sum;
  sum.fill(zero);
  const T inv_r = sqrt(inv_r2);
  T v_mm = radius_ * inv_r;  // V̄_00 = R/r
  if (inv_r2_out) *inv_r2_out = inv_r2;
  if (inv_r_out) *inv_r_out = inv_r;
  T w_mm = zero;
  const Term<K>* t = table.terms.data();
  for (int m = 0; m <= table.order; ++m) {
    if (m > 0) {
      const T v_next = sectoral_[m] * (xs * v_mm - ys * w_mm);
      w_mm = sectoral_[m] * (xs * w_mm + ys * v_mm);
      v_mm = v_next;
    }
    // W̄_n0 ≡ 0: the zonal column needs no W arithmetic (a branch on the order, not on T).
    const bool zonal = m == 0;
    T v1 = v_mm, w1 = w_mm;  // V̄_{n−1,m}, W̄_{n−1,m}
    T v2 = zero, w2 = zero;  // V̄_{n−2,m}, W̄_{n−2,m}
    for (int n = m; n <= table.degree; ++n, ++t) {
      if (n > m) {
        T v = (t->a * zs) * v1;
        if (n > m + 1) v -= (t->b * rho) * v2;
        v2 = v1;
        v1 = v;
        if (!zonal) {
          T w = (t->a * zs) * w1;
          if (n > m + 1) w -= (t->b * rho) * w2;
          w2 = w1;
          w1 = w;
        }
      }
      for (int k = 0; k < K; ++k) {
        add_scaled(sum[k], t->c[k], v1);
        if (!zonal) add_scaled(sum[k], t->s[k], w1);
      }
    }
  }
  return sum;
}

template <class T>
Vec3<T> SphericalHarmonicGravity::sum_acceleration(const Vec3<T>& r, bool with_central) const {
  if constexpr (std::is_same_v<T, double>) {
    const double r2 = r.squaredNorm();
    if (!(r2 > 0.0) || !std::isfinite(r2))
      throw NumericalError("gravity acceleration: position is zero or not finite");
  }
  T inv_r2 = 0.0, inv_r = 0.0;
  const std::array<T, 3> a = sweep(first_, r, &inv_r2, &inv_r);
  Vec3<T> result(a[0], a[1], a[2]);
  if (with_central) {
    const T k = (-central_gm_ * inv_r2) * inv_r;  // −GM/r³
    result(0) += k * r(0);
    result(1) += k * r(1);
    result(2) += k * r(2);
  }
  return result;
}

template <class T>
T SphericalHarmonicGravity::potential(const Vec3<T>& r) const {
  if constexpr (std::is_same_v<T, double>) {
    const double r2 = r.squaredNorm();
    if (!(r2 > 0.0) || !std::isfinite(r2))
      throw NumericalError("gravity potential: position is zero or not finite");
  }
  return sweep(potential_, r)[0];
}

}  // namespace sk
