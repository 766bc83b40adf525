// Independent reference evaluations of a spherical-harmonic field for the gravity tests. Both work
// in spherical coordinates (r, φ, λ) and in long double, and share no code with sk/env/gravity_*:
//  - unnormalised_reference: textbook P_nm(u) = (1−u²)^{m/2} d^m P_n/du^m with P_n from its
//  explicit
//    polynomial (Rodrigues), unnormalised C_nm = N_nm C̄_nm with factorials; good to degree ~12.
//  - normalised_reference: the classical latitude recursion for P̄_nm(sin φ) and
//    dP̄_nm/dφ = sqrt(k (n−m)(n+m+1)) P̄_{n,m+1} − m tan φ P̄_nm (k = ½ for m = 0); good to high
//    degree away from the poles.
// The spherical partials are turned into Cartesian components with the chain rule (Vallado,
// Fundamentals of Astrodynamics, 4th ed., Eq. 8-27). The central term is excluded (n ≥ 1).
#pragma once

#include <cmath>
#include <vector>

#include "sk/core/types.hpp"
#include "sk/env/gravity_model.hpp"

namespace sk::test {

using ld = long double;

struct SphericalPartials {
  ld du_dr = 0, du_dphi = 0, du_dlambda = 0;
};

inline Vec3d cartesian_from_partials(const Vec3d& pos, const SphericalPartials& p) {
  const ld x = pos(0), y = pos(1), z = pos(2);
  const ld rho2 = x * x + y * y, rho = std::sqrt(rho2);
  const ld r2 = rho2 + z * z, r = std::sqrt(r2);
  const ld common = p.du_dr / r - z / (r2 * rho) * p.du_dphi;
  return Vec3d(static_cast<double>(common * x - p.du_dlambda / rho2 * y),
               static_cast<double>(common * y + p.du_dlambda / rho2 * x),
               static_cast<double>(p.du_dr * z / r + rho / r2 * p.du_dphi));
}

inline ld factorial(int k) {
  ld f = 1;
  for (int i = 2; i <= k; ++i) f *= i;
  return f;
}

// d^k/du^k of the Legendre polynomial P_n, as polynomial coefficients (index = power of u).
inline std::vector<ld> legendre_derivative_polynomial(int n, int k) {
  std::vector<ld> p(static_cast<std::size_t>(n + 1), 0.0L);
  for (int j = 0; 2 * j <= n; ++j) {
    const ld binom_nj = factorial(n) / (factorial(j) * factorial(n - j));
    const ld binom = factorial(2 * n - 2 * j) / (factorial(n) * factorial(n - 2 * j));
    p[static_cast<std::size_t>(n - 2 * j)] =
        ((j % 2) ? -1.0L : 1.0L) * binom_nj * binom / std::pow(2.0L, n);
  }
  for (int d = 0; d < k; ++d) {
    std::vector<ld> q(p.size(), 0.0L);
    for (std::size_t i = 1; i < p.size(); ++i) q[i - 1] = p[i] * static_cast<ld>(i);
    p = q;
  }
  return p;
}

inline ld evaluate_polynomial(const std::vector<ld>& p, ld u) {
  ld sum = 0;
  for (std::size_t i = p.size(); i-- > 0;) sum = sum * u + p[i];
  return sum;
}

inline Vec3d unnormalised_reference(const GravityModel& model, int degree, int order,
                                    const Vec3d& pos) {
  const ld x = pos(0), y = pos(1), z = pos(2);
  const ld r = std::sqrt(x * x + y * y + z * z);
  const ld phi = std::atan2(z, std::sqrt(x * x + y * y)), lambda = std::atan2(y, x);
  const ld u = std::sin(phi), cphi = std::cos(phi);
  const ld gm = model.gm, ratio = model.radius / r;
  SphericalPartials p;
  for (int n = 1; n <= degree; ++n) {
    const ld rn = std::pow(ratio, n);
    for (int m = 0; m <= std::min(n, order); ++m) {
      // C_nm = N_nm C̄_nm, N_nm² = (2 − δ_m0)(2n + 1)(n − m)!/(n + m)!
      const ld norm =
          std::sqrt((m == 0 ? 1.0L : 2.0L) * (2 * n + 1) * factorial(n - m) / factorial(n + m));
      const ld c = norm * model.c(n, m), s = norm * model.s(n, m);
      const std::vector<ld> q = legendre_derivative_polynomial(n, m);
      const std::vector<ld> dq = legendre_derivative_polynomial(n, m + 1);
      const ld p_nm = std::pow(cphi, m) * evaluate_polynomial(q, u);
      ld dp_dphi = std::pow(cphi, m + 1) * evaluate_polynomial(dq, u);
      if (m > 0) dp_dphi -= m * std::pow(cphi, m - 1) * u * evaluate_polynomial(q, u);
      const ld cm = std::cos(m * lambda), sm = std::sin(m * lambda);
      const ld trig = c * cm + s * sm;
      p.du_dr += -gm / (r * r) * (n + 1) * rn * p_nm * trig;
      p.du_dphi += gm / r * rn * dp_dphi * trig;
      p.du_dlambda += gm / r * rn * m * p_nm * (s * cm - c * sm);
    }
  }
  return cartesian_from_partials(pos, p);
}

inline Vec3d normalised_reference(const GravityModel& model, int degree, int order,
                                  const Vec3d& pos) {
  const ld x = pos(0), y = pos(1), z = pos(2);
  const ld r = std::sqrt(x * x + y * y + z * z);
  const ld phi = std::atan2(z, std::sqrt(x * x + y * y)), lambda = std::atan2(y, x);
  const ld u = std::sin(phi), cphi = std::cos(phi), tphi = u / cphi;
  const int size = degree + 2;
  // pbar[n][m] for m ≤ n ≤ degree, one extra order for the derivative.
  std::vector<std::vector<ld>> pbar(static_cast<std::size_t>(size),
                                    std::vector<ld>(static_cast<std::size_t>(size + 1), 0.0L));
  pbar[0][0] = 1;
  for (int m = 0; m <= degree; ++m) {
    if (m > 0)
      pbar[m][m] =
          std::sqrt((m == 1 ? 3.0L : (2.0L * m + 1) / (2.0L * m))) * cphi * pbar[m - 1][m - 1];
    for (int n = m + 1; n <= degree; ++n) {
      const ld a = std::sqrt((2.0L * n + 1) * (2.0L * n - 1) / ((n - m) * (ld)(n + m)));
      const ld b = n >= m + 2 ? std::sqrt((2.0L * n + 1) * (n + m - 1) * (n - m - 1) /
                                          ((2.0L * n - 3) * (n + m) * (ld)(n - m)))
                              : 0.0L;
      pbar[n][m] = a * u * pbar[n - 1][m] - (n >= m + 2 ? b * pbar[n - 2][m] : 0.0L);
    }
  }
  const ld gm = model.gm, ratio = model.radius / r;
  SphericalPartials p;
  for (int n = 1; n <= degree; ++n) {
    const ld rn = std::pow(ratio, n);
    for (int m = 0; m <= std::min(n, order); ++m) {
      const ld c = model.c(n, m), s = model.s(n, m);
      const ld k = m == 0 ? 0.5L : 1.0L;
      const ld next = m < n ? pbar[n][m + 1] : 0.0L;
      const ld dp = std::sqrt(k * (n - m) * (ld)(n + m + 1)) * next - m * tphi * pbar[n][m];
      const ld cm = std::cos(m * lambda), sm = std::sin(m * lambda);
      const ld trig = c * cm + s * sm;
      p.du_dr += -gm / (r * r) * (n + 1) * rn * pbar[n][m] * trig;
      p.du_dphi += gm / r * rn * dp * trig;
      p.du_dlambda += gm / r * rn * m * pbar[n][m] * (s * cm - c * sm);
    }
  }
  return cartesian_from_partials(pos, p);
}

}  // namespace sk::test
