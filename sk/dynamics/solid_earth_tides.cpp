#include "sk/dynamics/solid_earth_tides.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sk/core/error.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/env/gravity.hpp"

namespace sk {

double SolidEarthTideSettings::love(int n, int m) const {
  if (n == 2) return m == 0 ? k20 : m == 1 ? k21 : k22;
  if (n == 3) return m == 0 ? k30 : m == 1 ? k31 : m == 2 ? k32 : k33;
  throw InternalError("solid Earth tides: Love number of degree " + std::to_string(n));
}

double normalized_legendre(int n, int m, double u) {
  const double c2 = std::max(0.0, 1.0 - u * u), c = std::sqrt(c2);
  switch (10 * n + m) {
    case 20: return std::sqrt(5.0) * 0.5 * (3.0 * u * u - 1.0);
    case 21: return std::sqrt(5.0 / 3.0) * 3.0 * u * c;
    case 22: return std::sqrt(5.0 / 12.0) * 3.0 * c2;
    case 30: return std::sqrt(7.0) * 0.5 * (5.0 * u * u * u - 3.0 * u);
    case 31: return std::sqrt(7.0 / 6.0) * 1.5 * (5.0 * u * u - 1.0) * c;
    case 32: return std::sqrt(7.0 / 60.0) * 15.0 * u * c2;
    case 33: return std::sqrt(7.0 / 360.0) * 15.0 * c2 * c;
    default: throw InternalError("normalized_legendre: only n = 2, 3");
  }
}

namespace {

void add_body(TideCoefficients& out, const Vec3d& b, double gm_ratio, const SolidEarthTideSettings& s) {
  const double rb = b.norm();
  if (!(rb > 0.0) || !std::isfinite(rb)) throw NumericalError("solid Earth tides: the body's position is not finite");
  const double sin_phi = b.z() / rb, lambda = std::atan2(b.y(), b.x());
  for (int n = 2; n <= 3; ++n) {
    const double scale = gm_ratio * std::pow(s.radius / rb, n + 1) / (2 * n + 1);
    for (int m = 0; m <= n; ++m) {
      const double k = s.love(n, m) * scale * normalized_legendre(n, m, sin_phi);
      // ΔC − iΔS = k e^(−imλ): ΔC = k cos mλ, ΔS = k sin mλ.
      out.dc[n][m] += k * std::cos(m * lambda);
      out.ds[n][m] += k * std::sin(m * lambda);
    }
  }
}

GravityModel tide_model(const TideCoefficients& c, const SolidEarthTideSettings& s) {
  GravityModel model("solid Earth tides", s.gm_earth, s.radius, "tide-free", 3, 3);
  model.set(0, 0, 0.0, 0.0);
  for (int n = 2; n <= 3; ++n)
    for (int m = 0; m <= n; ++m) model.set(n, m, c.dc[n][m], m == 0 ? 0.0 : c.ds[n][m]);
  return model;
}

}  // namespace

TideCoefficients solid_earth_tide_coefficients(const Vec3d& sun_itrf, const Vec3d& moon_itrf,
                                               const SolidEarthTideSettings& s) {
  TideCoefficients out;
  if (s.sun) add_body(out, sun_itrf, s.gm_sun / s.gm_earth, s);
  if (s.moon) add_body(out, moon_itrf, s.gm_moon / s.gm_earth, s);
  return out;
}

Vec3d tide_field_acceleration(const TideCoefficients& c, const Vec3d& r_itrf, const SolidEarthTideSettings& s,
                              Mat3d* gradient) {
  const SphericalHarmonicGravity field(tide_model(c, s), 3, 3);
  return field.acceleration(r_itrf, gradient);  // C̄_00 = 0: no central term
}

SolidEarthTides::SolidEarthTides(SolidEarthTideSettings settings) : settings_(settings) {
  for (int n = 2; n <= 3; ++n)
    for (int m = 0; m <= n; ++m)
      if (!std::isfinite(settings_.love(n, m)) || settings_.love(n, m) < 0.0 || settings_.love(n, m) > 1.0)
        throw InputError("solid Earth tides: Love number k" + std::to_string(n) + std::to_string(m) +
                         " must lie in [0, 1]");
  if (!(settings_.gm_earth > 0.0) || !(settings_.radius > 0.0))
    throw InputError("solid Earth tides: GM and R of the Earth must be positive");
}

void SolidEarthTides::check(const Dynamics& d) const {
  if (!d.earth_rotation) throw InputError("dynamics: solid Earth tides need the Earth rotation (GCRF to ITRF)");
  if (!d.ephemeris) throw InputError("dynamics: solid Earth tides need a Sun/Moon ephemeris");
}

TideCoefficients SolidEarthTides::coefficients(const DynamicsEnvironment& env) const {
  const Mat3d& R = env.gcrf_to_itrf;
  return solid_earth_tide_coefficients(Vec3d(R * env.sun), Vec3d(R * env.moon), settings_);
}

Vec3d SolidEarthTides::acceleration(const Dynamics&, const DynamicsEnvironment& env, const Vec3d& r, const Vec3d&,
                                    double) const {
  const Mat3d& R = env.gcrf_to_itrf;
  return R.transpose() * tide_field_acceleration(coefficients(env), Vec3d(R * r), settings_);
}

void SolidEarthTides::add_acceleration(const Dynamics&, DaEvaluation& e, Vec3<da::DA>& a) const {
  const SphericalHarmonicGravity field(tide_model(coefficients(e.env), settings_), 3, 3);
  const Vec3<da::DA> g = e.to_gcrf(field.perturbation_acceleration(e.to_itrf(e.r)));
  for (int i = 0; i < 3; ++i) a[i] += g[i];
}

void SolidEarthTides::add_gradient(const Dynamics&, const DynamicsEnvironment& env, const Vec3d& r, const Vec3d&,
                                   double, Mat3d& g, Mat3d&) const {
  const Mat3d& R = env.gcrf_to_itrf;
  Mat3d g_itrf;
  tide_field_acceleration(coefficients(env), Vec3d(R * r), settings_, &g_itrf);
  g += R.transpose() * g_itrf * R;
}

}  // namespace sk
