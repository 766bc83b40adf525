#include "sk/leo/drift_models.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sk/core/error.hpp"

namespace sk::leo {

namespace {

double prefactor(double orbital_period, const SunSecularSettings& s) {
  if (!(orbital_period > 0.0) || !(s.year > 0.0)) throw InputError("Sun secular drift: periods must be positive");
  return 1.5 * constants::pi * orbital_period / (s.year * s.year);
}

double argument(double local_time_hours) {
  if (!std::isfinite(local_time_hours)) throw InputError("Sun secular drift: the local time must be finite");
  return 4.0 * constants::pi * (local_time_hours / 24.0 - 0.5);
}

}  // namespace

double sun_secular_inclination_rate(double inclination, double local_time_hours, double orbital_period,
                                    const SunSecularSettings& s) {
  const double c = std::cos(0.5 * s.obliquity);
  return prefactor(orbital_period, s) * std::sin(inclination) * c * c * c * c * std::sin(argument(local_time_hours));
}

double sun_secular_raan_rate(double inclination, double local_time_hours, double orbital_period,
                             const SunSecularSettings& s) {
  const double c = std::cos(0.5 * s.obliquity), se = std::sin(s.obliquity);
  return prefactor(orbital_period, s) * std::cos(inclination) *
         (c * c * c * c * std::cos(argument(local_time_hours)) + 1.5 * se * se - 1.0);
}

}  // namespace sk::leo

// ---- [leodrift, issue #16 item 7] ---------------------------------------------------------------

namespace sk::leo {

namespace {

void check_orbit(const MeanOrbit& o, const char* who) {
  if (!(o.a > 0.0) || !std::isfinite(o.a) || !(o.e >= 0.0) || !(o.e < 1.0) || !std::isfinite(o.inclination) ||
      !std::isfinite(o.raan) || !std::isfinite(o.arg_perigee))
    throw InputError(std::string(who) + ": the orbit needs a > 0, 0 <= e < 1 and finite angles");
  if (std::abs(std::sin(o.inclination)) < 1e-9)
    throw InputError(std::string(who) + ": di/dt from Lagrange's equation needs sin i != 0");
}

// Kaula's inclination functions F_2mp (Cavallari 2019 Fig. 6.26).
double kaula_f2(int m, int p, double i) {
  const double s = std::sin(i), c = std::cos(i);
  switch (3 * m + p) {
    case 0: return -3 * s * s / 8;
    case 1: return 3 * s * s / 4 - 0.5;
    case 2: return -3 * s * s / 8;
    case 3: return 3 * s * (1 + c) / 4;
    case 4: return -1.5 * s * c;
    case 5: return -3 * s * (1 - c) / 4;
    case 6: return 3 * (1 + c) * (1 + c) / 4;
    case 7: return 1.5 * s * s;
    case 8: return 3 * (1 - c) * (1 - c) / 4;
    default: throw InternalError("kaula_f2");
  }
}

}  // namespace

double tides_secular_inclination_rate(double inclination, double local_time_hours, double orbital_period,
                                      double semi_major_axis, double k2, double earth_radius,
                                      const SunSecularSettings& settings) {
  if (!(semi_major_axis > earth_radius) || !std::isfinite(k2))
    throw InputError("tides secular drift: needs a > R_e and a finite k2");
  return k2 * std::pow(earth_radius / semi_major_axis, 5) *
         sun_secular_inclination_rate(inclination, local_time_hours, orbital_period, settings);
}

double tides_long_period_inclination_rate(const MeanOrbit& o, const double dc_bar[3], const double ds_bar[3],
                                          double theta_g, double gm, double R) {
  check_orbit(o, "tides long-period drift");
  const double norm[3] = {std::sqrt(5.0), std::sqrt(5.0 / 3.0), std::sqrt(5.0 / 12.0)};  // C = N C̄
  double A[3], B[3];
  for (int m = 1; m <= 2; ++m) {
    const double c = norm[m] * dc_bar[m], s = norm[m] * ds_bar[m];
    A[m] = c * std::cos(m * theta_g) - s * std::sin(m * theta_g);
    B[m] = c * std::sin(m * theta_g) + s * std::cos(m * theta_g);
  }
  const double a = o.a, e2 = o.e * o.e, si = std::sin(o.inclination), ci = std::cos(o.inclination);
  const double G = std::pow(1.0 - e2, -1.5), k = G * gm * R * R / (a * a * a);
  const double d211 = -1.5 * k * si * ci * (A[1] * std::cos(o.raan) + B[1] * std::sin(o.raan));
  const double d221 = 3.0 * k * si * si * (B[2] * std::cos(2 * o.raan) - A[2] * std::sin(2 * o.raan));
  const double n = std::sqrt(gm / (a * a * a));
  return -(d211 + d221) / (n * a * a * std::sqrt(1.0 - e2) * si);
}

MoonDirection moon_direction(const Vec3d& r, const Vec3d& v) {
  const Vec3d h = r.cross(v);
  if (!(h.norm() > 0.0) || !std::isfinite(h.norm())) throw InputError("Moon direction: needs a finite, non-radial state");
  const Vec3d w = h.normalized();
  MoonDirection m;
  m.distance = r.norm();
  m.inclination = std::acos(std::clamp(w.z(), -1.0, 1.0));
  m.raan = std::atan2(w.x(), -w.y());
  const Vec3d node(std::cos(m.raan), std::sin(m.raan), 0.0);
  m.arg_latitude = std::atan2(r.dot(w.cross(node)), r.dot(node));
  return m;
}

double MoonTerms::total() const {
  double t = 0;
  for (int m = 1; m <= 2; ++m)
    for (int h = 0; h <= 2; ++h) t += term[m][h];
  return t;
}

MoonTerms moon_long_period_inclination_rate(const MeanOrbit& o, const MoonDirection& moon, double gm_moon, double gm,
                                            int points) {
  check_orbit(o, "Moon long-period drift");
  if (!(moon.distance > 0.0) || points < 4) throw InputError("Moon long-period drift: needs r_M > 0 and >= 4 points");
  // Trapezoidal rule of ∫₀^{2π} (1 + e cos ν)⁻⁴ dν (periodic: exact to rounding for e ≪ 1).
  double integral = 0;
  for (int k = 0; k < points; ++k) integral += std::pow(1.0 + o.e * std::cos(2 * constants::pi * k / points), -4);
  integral *= 2 * constants::pi / points;
  const double n = std::sqrt(gm / (o.a * o.a * o.a));
  const double common = gm_moon / std::pow(moon.distance, 3) * std::pow(1.0 - o.e * o.e, 3) * integral /
                        (2 * constants::pi * n * std::sin(o.inclination));
  MoonTerms out;
  const double c[3] = {0.0, 1.0 / 3.0, 1.0 / 12.0};
  for (int m = 1; m <= 2; ++m)
    for (int h = 0; h <= 2; ++h)
      out.term[m][h] = common * c[m] * m * kaula_f2(m, 1, o.inclination) * kaula_f2(m, h, moon.inclination) *
                       std::sin(m * (o.raan - moon.raan) - (2 - 2 * h) * moon.arg_latitude);
  return out;
}

double lamy_azema_inclination_rate(const MeanOrbit& o, const Vec3d& body, double gm_body, double gm) {
  check_orbit(o, "Lamy-Azema drift");
  const double d = body.norm();
  if (!(d > 0.0) || !std::isfinite(d)) throw InputError("Lamy-Azema drift: the body's position must be finite");
  const double cO = std::cos(o.raan), sO = std::sin(o.raan), ci = std::cos(o.inclination), si = std::sin(o.inclination);
  const double cw = std::cos(o.arg_perigee), sw = std::sin(o.arg_perigee);
  const Vec3d node(cO, sO, 0.0), w(si * sO, -si * cO, ci), m = w.cross(node);
  const Vec3d P = cw * node + sw * m, Q = -sw * node + cw * m;
  const Vec3d s = body / d;
  const double X = s.dot(P), Y = s.dot(Q), Z = s.dot(w), e2 = o.e * o.e;
  const double n = std::sqrt(gm / (o.a * o.a * o.a));
  return 1.5 * gm_body / (n * d * d * d) * Z / std::sqrt(1.0 - e2) * (cw * (1.0 + 4.0 * e2) * X - sw * (1.0 - e2) * Y);
}

double king_hele_inclination_to_sma_ratio(const MeanOrbit& o, const KingHeleSettings& s, double gm) {
  check_orbit(o, "King-Hele drag drift");
  if (!(o.e < 0.2)) throw InputError("King-Hele drag drift: valid for e < 0.2");
  if (!(s.scale_height > 0.0) || !std::isfinite(s.zeta)) throw InputError("King-Hele drag drift: needs H > 0 and a finite zeta");
  const double a = o.a, e = o.e, n = std::sqrt(gm / (a * a * a));
  const double rp = a * (1.0 - e), vp = std::sqrt(gm * (1.0 + e) / rp);
  const double wd = s.zeta * s.earth_rate;
  const double q = 1.0 - rp * wd * std::cos(o.inclination) / vp, Q = q * q;
  const double c = a * e / s.scale_height;
  const double I0 = std::cyl_bessel_i(0.0, c), I1 = std::cyl_bessel_i(1.0, c), I2 = std::cyl_bessel_i(2.0, c);
  return 0.25 * wd * std::sin(o.inclination) / (a * n * std::sqrt(Q)) *
         (I0 - 2 * e * I1 + (I2 - 2 * e * I1) * std::cos(2 * o.arg_perigee)) / (I0 + 2 * e * I1);
}

}  // namespace sk::leo
