// Equinoctial orbital elements (EOE) of Dani 2022 Eq. 2.19 / 4.1 (after Gazzino 2017) and their
// conversion to and from the inertial Cartesian state: x = [a, e_x, e_y, i_x, i_y, l] with
// e_x = e cos(ω+Ω), e_y = e sin(ω+Ω), i_x = tan(i/2) cos Ω, i_y = tan(i/2) sin Ω and
// l = Ω + ω + M − Θ(t), the mean longitude counted from the Greenwich meridian (Θ the sidereal angle
// of the model's Earth-fixed frame). In the notation of Broucke & Cefola 1972 (sk/orbit/equinoctial)
// e_x = k, e_y = h, i_x = q, i_y = p and l = λ − Θ (retrograde factor +1: regular at e = 0 and i = 0,
// the geostationary case). Templated on the scalar so that Eigen's AutoDiffScalar gives exact
// Jacobians (∂x/∂(r, v) for the Gauss rates, ∂r/∂x for the SMD constraint of Dani 2022 Eq. 4.22).
#pragma once

#include <cmath>

#include <Eigen/Dense>

#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"
#include "sk/orbit/scalar.hpp"

namespace sk::cam {

template <class T>
using Vec6T = Eigen::Matrix<T, 6, 1>;

// EOE → [r, v] for the gravitational parameter mu (any consistent units) and sidereal angle theta.
// λ = F + e_y cos F − e_x sin F is solved for the eccentric longitude F by Newton's method (from
// F = λ; 8 iterations bring e < 0.1 to round-off, and carry the derivatives along for AutoDiff).
template <class T>
Vec6T<T> eoe_to_cartesian(const Vec6T<T>& x, double theta, double mu) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T& a = x(0);
  const T& k = x(1);  // e_x
  const T& h = x(2);  // e_y
  const T& q = x(3);  // i_x
  const T& p = x(4);  // i_y
  const T lambda = x(5) + theta;
  T F = lambda;
  for (int it = 0; it < 8; ++it) {
    const T g = F + h * cos(F) - k * sin(F) - lambda;
    const T dg = 1.0 - h * sin(F) - k * cos(F);
    F = F - g / dg;
  }
  const T cF = cos(F), sF = sin(F);
  const T beta = 1.0 / (1.0 + sqrt(1.0 - h * h - k * k));
  const T n = sqrt(mu / (a * a * a));
  const T r = a * (1.0 - k * cF - h * sF);
  const T X = a * ((1.0 - h * h * beta) * cF + h * k * beta * sF - k);
  const T Y = a * ((1.0 - k * k * beta) * sF + h * k * beta * cF - h);
  const T Xd = a * a * n / r * (h * k * beta * cF - (1.0 - h * h * beta) * sF);
  const T Yd = a * a * n / r * ((1.0 - k * k * beta) * cF - h * k * beta * sF);
  const T c = 1.0 / (1.0 + p * p + q * q);
  Eigen::Matrix<T, 3, 1> f, g;
  f << c * (1.0 - p * p + q * q), c * 2.0 * p * q, c * (-2.0 * p);
  g << c * 2.0 * p * q, c * (1.0 + p * p - q * q), c * 2.0 * q;
  Vec6T<T> rv;
  rv.template head<3>() = X * f + Y * g;
  rv.template tail<3>() = Xd * f + Yd * g;
  return rv;
}

// [r, v] → EOE (the inverse of eoe_to_cartesian). l is returned in (−π, π] (the wrap is decided on
// the value, so derivatives are unaffected). Elliptic, non-retrograde orbits only (the caller checks).
template <class T>
Vec6T<T> cartesian_to_eoe(const Vec6T<T>& rv, double theta, double mu) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Eigen::Matrix<T, 3, 1> r = rv.template head<3>();
  const Eigen::Matrix<T, 3, 1> v = rv.template tail<3>();
  const T radius = r.norm();
  const T v2 = v.squaredNorm();
  const Eigen::Matrix<T, 3, 1> hv = r.cross(v);
  const Eigen::Matrix<T, 3, 1> w = hv / hv.norm();
  const T a = 1.0 / (2.0 / radius - v2 / mu);
  const T p = w(0) / (1.0 + w(2));
  const T q = -w(1) / (1.0 + w(2));
  const T c = 1.0 / (1.0 + p * p + q * q);
  Eigen::Matrix<T, 3, 1> f, g;
  f << c * (1.0 - p * p + q * q), c * 2.0 * p * q, c * (-2.0 * p);
  g << c * 2.0 * p * q, c * (1.0 + p * p - q * q), c * 2.0 * q;
  const Eigen::Matrix<T, 3, 1> e_vec = ((v2 - mu / radius) * r - r.dot(v) * v) / mu;
  const T h = e_vec.dot(g);
  const T k = e_vec.dot(f);
  const T L = atan2(r.dot(g), r.dot(f));
  const T b = 1.0 / (1.0 + sqrt(1.0 - h * h - k * k));
  const T sL = sin(L), cL = cos(L);
  // atan2 with a positive second argument (|k cos L + h sin L| ≤ e < 1): the atan of Broucke–Cefola.
  const T num = b * (k * sL - h * cL);
  const T den = 1.0 + b * (k * cL + h * sL);
  const T F = L - 2.0 * atan2(num, den);
  T l = F - k * sin(F) + h * cos(F);
  using sk::orbit::constant_part;
  const double lv = constant_part(l) - theta;
  l += orbit::wrap_angle(lv) - lv - theta;  // a constant shift: derivatives untouched
  Vec6T<T> x;
  x << a, k, h, q, p, l;
  return x;
}

}  // namespace sk::cam
