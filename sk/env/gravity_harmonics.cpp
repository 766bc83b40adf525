// Precomputation of the recursion and derivative coefficients for SphericalHarmonicGravity, and the
// double-precision acceleration + gradient evaluation.
#include "sk/env/gravity_harmonics.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

namespace sk {
namespace {

// A harmonic series Σ C_nm V̄_nm + S_nm W̄_nm up to some degree (triangular storage, all orders).
struct Series {
  explicit Series(int degree_)
      : degree(degree_),
        c(static_cast<std::size_t>((degree_ + 1) * (degree_ + 2) / 2), 0.0),
        s(c.size(), 0.0) {}
  static std::size_t at(int n, int m) { return static_cast<std::size_t>(n * (n + 1) / 2 + m); }
  double& C(int n, int m) { return c[at(n, m)]; }
  double& S(int n, int m) { return s[at(n, m)]; }
  double C(int n, int m) const { return c[at(n, m)]; }
  double S(int n, int m) const { return s[at(n, m)]; }
  int degree;
  std::vector<double> c, s;
};

// Normalisation ratios of the derivative rules (M&G Eq. 3.33 with V̄_nm = N_nm V_nm); each is the
// unnormalised factor times N_nm / N_{n+1,m'}:
//   R ∂V̄_n0/∂x = −α0 V̄_{n+1,1}                         α0 = N_n0/N_{n+1,1}
//   R ∂V̄_nm/∂x = ½(−α V̄_{n+1,m+1} + β V̄_{n+1,m−1})     α = N_nm/N_{n+1,m+1}
//   R ∂W̄_nm/∂x = ½(−α W̄_{n+1,m+1} + β W̄_{n+1,m−1})     β = (n−m+2)(n−m+1) N_nm/N_{n+1,m−1}
//   R ∂V̄_nm/∂y = ½(−α W̄_{n+1,m+1} − β W̄_{n+1,m−1})     (R ∂V̄_n0/∂y = −α0 W̄_{n+1,1})
//   R ∂W̄_nm/∂y = ½( α V̄_{n+1,m+1} + β V̄_{n+1,m−1})
//   R ∂V̄_nm/∂z = −γ V̄_{n+1,m},  R ∂W̄_nm/∂z = −γ W̄_{n+1,m}   γ = (n−m+1) N_nm/N_{n+1,m}
double alpha0(int n) { return std::sqrt((2.0 * n + 1) * (n + 1) * (n + 2) / (2.0 * (2 * n + 3))); }
double alpha(int n, int m) {
  return std::sqrt((2.0 * n + 1) * (n + m + 1) * (n + m + 2) / (2.0 * n + 3));
}
double beta(int n, int m) {
  const double k = m == 1 ? 2.0 : 1.0;  // N_{n+1,0} lacks the factor 2 of the other orders
  return std::sqrt(k * (2.0 * n + 1) * (n - m + 1) * (n - m + 2) / (2.0 * n + 3));
}
double gamma(int n, int m) {
  return std::sqrt((2.0 * n + 1) * (n + m + 1) * (n - m + 1) / (2.0 * n + 3));
}

enum class Axis { x, y, z };

// R ∂/∂axis of a series, as a series of one degree higher.
Series derivative(const Series& in, Axis axis) {
  Series out(in.degree + 1);
  for (int n = 0; n <= in.degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      const double c = in.C(n, m);
      const double s = m == 0 ? 0.0 : in.S(n, m);  // W̄_n0 ≡ 0
      if (c == 0.0 && s == 0.0) continue;
      const int up = n + 1;
      if (axis == Axis::z) {
        const double g = gamma(n, m);
        out.C(up, m) -= g * c;
        if (m > 0) out.S(up, m) -= g * s;
        continue;
      }
      if (m == 0) {
        if (axis == Axis::x)
          out.C(up, 1) -= alpha0(n) * c;
        else
          out.S(up, 1) -= alpha0(n) * c;
        continue;
      }
      const double ha = 0.5 * alpha(n, m), hb = 0.5 * beta(n, m);
      if (axis == Axis::x) {
        out.C(up, m + 1) -= ha * c;
        out.S(up, m + 1) -= ha * s;
        out.C(up, m - 1) += hb * c;
        if (m - 1 > 0) out.S(up, m - 1) += hb * s;
      } else {
        out.S(up, m + 1) -= ha * c;
        out.C(up, m + 1) += ha * s;
        if (m - 1 > 0) out.S(up, m - 1) -= hb * c;
        out.C(up, m - 1) += hb * s;
      }
    }
  }
  return out;
}

// V̄_nm = a zs V̄_{n−1,m} − b ρ V̄_{n−2,m} (normalised form of M&G Eq. 3.30).
double recursion_a(int n, int m) {
  return std::sqrt((2.0 * n + 1) * (2.0 * n - 1) / ((n - m) * static_cast<double>(n + m)));
}
double recursion_b(int n, int m) {
  if (n < m + 2) return 0.0;
  return std::sqrt((2.0 * n + 1) * (n + m - 1) * (n - m - 1) /
                   ((2.0 * n - 3) * (n + m) * static_cast<double>(n - m)));
}

template <class Table>
void fill_recursion(Table& table, int degree, int order) {
  table.degree = degree;
  table.order = std::min(order, degree);
  table.terms.clear();
  for (int m = 0; m <= table.order; ++m)
    for (int n = m; n <= degree; ++n) {
      typename std::decay_t<decltype(table.terms)>::value_type term{};
      term.a = n > m ? recursion_a(n, m) : 0.0;
      term.b = recursion_b(n, m);
      table.terms.push_back(term);
    }
}

// Copies series k (scaled) into slot `slot` of every term of the table; entries the series does not
// reach stay zero.
template <class Table>
void load_series(Table& table, int slot, const Series& series, double scale) {
  std::size_t i = 0;
  for (int m = 0; m <= table.order; ++m)
    for (int n = m; n <= table.degree; ++n, ++i) {
      if (n > series.degree) continue;
      table.terms[i].c[slot] = scale * series.C(n, m);
      table.terms[i].s[slot] = m == 0 ? 0.0 : scale * series.S(n, m);
    }
}

}  // namespace

SphericalHarmonicGravity::SphericalHarmonicGravity(const GravityModel& model, int degree, int order)
    : gm_(model.gm),
      radius_(model.radius),
      central_gm_(model.gm * model.c(0, 0)),
      degree_(degree),
      order_(order) {
  if (degree < 0 || order < 0 || order > degree || degree > model.max_degree ||
      order > model.max_order)
    throw InputError("SphericalHarmonicGravity: degree/order " + std::to_string(degree) + "/" +
                     std::to_string(order) + " not available in model '" + model.name + "' (max " +
                     std::to_string(model.max_degree) + "/" + std::to_string(model.max_order) +
                     ")");
  if (!(gm_ > 0.0) || !(radius_ > 0.0) || !std::isfinite(gm_) || !std::isfinite(radius_))
    throw InputError("SphericalHarmonicGravity: model '" + model.name +
                     "' has no valid GM and radius");

  Series field(degree);
  for (int n = 0; n <= degree; ++n)
    for (int m = 0; m <= std::min(n, order); ++m) {
      field.C(n, m) = check_finite(model.c(n, m), "gravity coefficient C");
      field.S(n, m) = check_finite(model.s(n, m), "gravity coefficient S");
    }

  // Potential keeps the central term; the derivative tables exclude it (it is added analytically,
  // which keeps the perturbation sum free of the large GM/r² term).
  Series non_central = field;
  non_central.C(0, 0) = 0.0;
  const Series dx = derivative(non_central, Axis::x);
  const Series dy = derivative(non_central, Axis::y);
  const Series dz = derivative(non_central, Axis::z);
  const Series dxx = derivative(dx, Axis::x), dxy = derivative(dx, Axis::y),
               dxz = derivative(dx, Axis::z), dyy = derivative(dy, Axis::y),
               dyz = derivative(dy, Axis::z), dzz = derivative(dz, Axis::z);

  const int max_m = degree + 2;
  sectoral_.assign(static_cast<std::size_t>(max_m + 1), 0.0);
  for (int m = 1; m <= max_m; ++m)
    sectoral_[m] = std::sqrt((m == 1 ? 2.0 : 1.0) * (2.0 * m + 1) / (2.0 * m));

  fill_recursion(potential_, degree, order);
  load_series(potential_, 0, field, gm_ / radius_);

  const double k1 = gm_ / (radius_ * radius_);
  const double k2 = k1 / radius_;
  fill_recursion(first_, degree + 1, order + 1);
  load_series(first_, 0, dx, k1);
  load_series(first_, 1, dy, k1);
  load_series(first_, 2, dz, k1);

  fill_recursion(second_, degree + 2, order + 2);
  load_series(second_, 0, dx, k1);
  load_series(second_, 1, dy, k1);
  load_series(second_, 2, dz, k1);
  load_series(second_, 3, dxx, k2);
  load_series(second_, 4, dxy, k2);
  load_series(second_, 5, dxz, k2);
  load_series(second_, 6, dyy, k2);
  load_series(second_, 7, dyz, k2);
  load_series(second_, 8, dzz, k2);
}

Vec3d SphericalHarmonicGravity::acceleration(const Vec3d& r, Mat3d* gradient) const {
  if (gradient == nullptr) return sum_acceleration(r, true);
  const double r2 = r.squaredNorm();
  if (!(r2 > 0.0) || !std::isfinite(r2))
    throw NumericalError("gravity acceleration: position is zero or not finite");
  const std::array<double, 9> q = sweep(second_, r);

  const double inv_r2 = 1.0 / r2;
  const double inv_r3 = inv_r2 * std::sqrt(inv_r2);
  // Central term: a = −GM r/r³, ∂a/∂r = GM (3 r rᵀ/r⁵ − I/r³).
  const Vec3d a = Vec3d(q[0], q[1], q[2]) - central_gm_ * inv_r3 * r;
  Mat3d& g = *gradient;
  g << q[3], q[4], q[5],  //
      q[4], q[6], q[7],   //
      q[5], q[7], q[8];
  g += central_gm_ * inv_r3 * (3.0 * inv_r2 * (r * r.transpose()) - Mat3d::Identity());
  return a;
}

}  // namespace sk
