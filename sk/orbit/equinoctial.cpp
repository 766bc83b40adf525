#include "sk/orbit/equinoctial.hpp"

#include <cmath>
#include <string>

#include "sk/core/error.hpp"
#include "sk/orbit/errors.hpp"
#include "sk/orbit/kepler.hpp"
#include "sk/orbit/keplerian.hpp"
#include "sk/orbit/scalar.hpp"

namespace sk::orbit {

namespace {

// tan^I(i/2) beyond which the orbit is treated as sitting on the singular inclination (within
// 2e-8 rad of it): the elements p, q lose their meaning there.
constexpr double max_tan_half_inclination = 1e8;

void check_retrograde_factor(int retrograde_factor) {
  if (retrograde_factor != 1 && retrograde_factor != -1) {
    throw_input_error("retrograde_factor",
                      "must be +1 or -1, got " + std::to_string(retrograde_factor));
  }
}

void check_not_singular(double tan_half, int retrograde_factor) {
  if (!(tan_half <= max_tan_half_inclination)) {
    const char* message = retrograde_factor == 1
                              ? "orbit at i = 180 deg, singular for equinoctial elements with "
                                "retrograde factor +1; use -1"
                              : "orbit at i = 0, singular for equinoctial elements with "
                                "retrograde factor -1; use +1";
    throw_input_error("inclination", message);
  }
}

}  // namespace

Mat3d equinoctial_frame(double p, double q, int retrograde_factor) {
  check_retrograde_factor(retrograde_factor);
  const double I = retrograde_factor;
  const double c = 1.0 / (1.0 + p * p + q * q);
  Mat3d m;
  m.col(0) << c * (1.0 - p * p + q * q), c * 2.0 * p * q, c * (-2.0 * I * p);
  m.col(1) << c * 2.0 * I * p * q, c * (1.0 + p * p - q * q) * I, c * 2.0 * q;
  m.col(2) << c * 2.0 * p, c * (-2.0 * q), c * (1.0 - p * p - q * q) * I;
  return m;
}

double eccentric_longitude_from_mean(double mean_longitude, double h, double k) {
  const double e = std::hypot(h, k);
  if (e == 0.0) return mean_longitude;
  const double lon_periapsis = std::atan2(h, k);
  return lon_periapsis + eccentric_from_mean(mean_longitude - lon_periapsis, e);
}

CartesianState<double> equinoctial_to_cartesian(const Equinoctial& eq, double mu) {
  const double e2 = eq.h * eq.h + eq.k * eq.k;
  if (!(eq.a > 0.0) || !(e2 < 1.0)) {
    throw_input_error("equinoctial", "elliptic orbit needed: a > 0 and h^2 + k^2 < 1");
  }
  check_not_singular(std::hypot(eq.p, eq.q), eq.retrograde_factor);
  const Mat3d fgw = equinoctial_frame(eq.p, eq.q, eq.retrograde_factor);
  const double h = eq.h, k = eq.k;
  const double F = eccentric_longitude_from_mean(eq.mean_longitude, h, k);
  const double cF = std::cos(F), sF = std::sin(F);
  const double b = 1.0 / (1.0 + std::sqrt(1.0 - e2));
  const double radius = eq.a * (1.0 - k * cF - h * sF);
  const double n = std::sqrt(mu / (eq.a * eq.a * eq.a));
  // Coordinates in the (f̂, ĝ) plane, Danielson et al. (1995) eqs. 2.1.4-(3)–(4).
  const double X1 = eq.a * ((1.0 - h * h * b) * cF + h * k * b * sF - k);
  const double Y1 = eq.a * ((1.0 - k * k * b) * sF + h * k * b * cF - h);
  const double rate = n * eq.a * eq.a / radius;
  const double X1_dot = rate * (h * k * b * cF - (1.0 - h * h * b) * sF);
  const double Y1_dot = rate * ((1.0 - k * k * b) * cF - h * k * b * sF);
  CartesianState<double> s;
  s.r = X1 * fgw.col(0) + Y1 * fgw.col(1);
  s.v = X1_dot * fgw.col(0) + Y1_dot * fgw.col(1);
  return s;
}

Equinoctial cartesian_to_equinoctial(const CartesianState<double>& s, double mu,
                                     int retrograde_factor) {
  check_retrograde_factor(retrograde_factor);
  const double I = retrograde_factor;
  const Vec3d& r = s.r;
  const Vec3d& v = s.v;
  check_finite_all(r, "position");
  check_finite_all(v, "velocity");
  const double radius = r.norm();
  const double v2 = v.squaredNorm();
  const Vec3d h_vec = r.cross(v);
  if (!(radius > 0.0) || !(h_vec.norm() > 1e-14 * radius * std::sqrt(v2))) {
    throw_input_error("velocity", "rectilinear or zero-radius state has no orbit plane");
  }
  const double inv_a = 2.0 / radius - v2 / mu;
  if (!(inv_a * radius > 1e-12)) {
    throw_input_error("velocity", "equinoctial elements need an elliptic orbit (negative energy)");
  }
  const Vec3d w = h_vec.normalized();
  // 1 + I w_z without cancellation when I w_z < 0: (1 + x)(1 − x) = w_x² + w_y² for a unit w.
  const double Iwz = I * w(2);
  const double one_plus_Iwz = Iwz >= 0.0 ? 1.0 + Iwz : (w(0) * w(0) + w(1) * w(1)) / (1.0 - Iwz);
  Equinoctial eq;
  eq.retrograde_factor = retrograde_factor;
  eq.a = 1.0 / inv_a;
  eq.p = w(0) / one_plus_Iwz;
  eq.q = -w(1) / one_plus_Iwz;
  check_not_singular(std::hypot(eq.p, eq.q), retrograde_factor);
  const Mat3d fgw = equinoctial_frame(eq.p, eq.q, retrograde_factor);
  const Vec3d e_vec = ((v2 - mu / radius) * r - r.dot(v) * v) / mu;
  eq.h = e_vec.dot(fgw.col(1));
  eq.k = e_vec.dot(fgw.col(0));
  const double e2 = eq.h * eq.h + eq.k * eq.k;
  if (!(e2 < 1.0)) {
    throw_input_error("velocity", "equinoctial elements need e < 1");
  }
  // True longitude in the (f̂, ĝ) plane → eccentric longitude (same identity as
  // eccentric_from_true, written with h and k so that e = 0 is regular) → mean longitude.
  const double L = std::atan2(r.dot(fgw.col(1)), r.dot(fgw.col(0)));
  const double b = 1.0 / (1.0 + std::sqrt(1.0 - e2));
  const double sL = std::sin(L), cL = std::cos(L);
  const double F =
      L - 2.0 * std::atan(b * (eq.k * sL - eq.h * cL) / (1.0 + b * (eq.k * cL + eq.h * sL)));
  eq.mean_longitude = F - eq.k * std::sin(F) + eq.h * std::cos(F);
  return eq;
}

Equinoctial keplerian_to_equinoctial(const Keplerian& k, int retrograde_factor) {
  check_retrograde_factor(retrograde_factor);
  if (!(k.a > 0.0) || !(k.e >= 0.0 && k.e < 1.0)) {
    throw_input_error("eccentricity", "equinoctial elements need an elliptic orbit");
  }
  const double I = retrograde_factor;
  const double lon_periapsis = k.argp + I * k.raan;
  // tan^I(i/2); for I = −1, cot(i/2) = tan((π − i)/2) stays accurate near i = π.
  const double t =
      retrograde_factor == 1 ? std::tan(0.5 * k.i) : std::tan(0.5 * (constants::pi - k.i));
  check_not_singular(t, retrograde_factor);
  Equinoctial eq;
  eq.retrograde_factor = retrograde_factor;
  eq.a = k.a;
  eq.h = k.e * std::sin(lon_periapsis);
  eq.k = k.e * std::cos(lon_periapsis);
  eq.p = t * std::sin(k.raan);
  eq.q = t * std::cos(k.raan);
  eq.mean_longitude = mean_from_true(k.true_anomaly, k.e) + lon_periapsis;
  return eq;
}

Keplerian equinoctial_to_keplerian(const Equinoctial& eq) {
  check_retrograde_factor(eq.retrograde_factor);
  const double I = eq.retrograde_factor;
  Keplerian k;
  k.a = eq.a;
  k.e = std::hypot(eq.h, eq.k);
  if (!(k.a > 0.0) || !(k.e < 1.0)) {
    throw_input_error("equinoctial", "elliptic orbit needed: a > 0 and h^2 + k^2 < 1");
  }
  const double t = std::hypot(eq.p, eq.q);
  check_not_singular(t, eq.retrograde_factor);
  const double half_i = std::atan(t);
  k.i = eq.retrograde_factor == 1 ? 2.0 * half_i : constants::pi - 2.0 * half_i;
  // sin i = 2t/(1 + t²) for either factor.
  const bool equatorial = 2.0 * t / (1.0 + t * t) <= equatorial_sine_threshold;
  k.raan = equatorial ? 0.0 : std::atan2(eq.p, eq.q);
  const double lon_periapsis = std::atan2(eq.h, eq.k);
  const double nu = true_from_mean(eq.mean_longitude - lon_periapsis, k.e);
  if (k.e > circular_eccentricity_threshold) {
    k.argp = wrap_angle(lon_periapsis - I * k.raan);
    k.true_anomaly = wrap_angle(nu);
  } else {
    k.argp = 0.0;
    k.true_anomaly = wrap_angle(nu + lon_periapsis - I * k.raan);
  }
  return k;
}

}  // namespace sk::orbit
