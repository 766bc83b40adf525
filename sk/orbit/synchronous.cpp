#include "sk/orbit/synchronous.hpp"

#include <erfa.h>

#include <cmath>
#include <string>

#include "sk/core/error.hpp"
#include "sk/orbit/equinoctial.hpp"
#include "sk/orbit/errors.hpp"
#include "sk/orbit/scalar.hpp"

namespace sk::orbit {

double geostationary_radius(double mu, double omega) {
  if (!(mu > 0.0) || !(omega != 0.0) || !std::isfinite(omega)) {
    throw_input_error("omega", "geostationary radius needs mu > 0 and a finite omega != 0");
  }
  return std::cbrt(mu / (omega * omega));
}

SynchronousElements cartesian_to_synchronous(const CartesianState<double>& s, double slot_longitude,
                                             double sidereal_angle, double mu, double n_geo) {
  check_finite(slot_longitude, "slot longitude");
  check_finite(sidereal_angle, "sidereal angle");
  const Equinoctial eq = cartesian_to_equinoctial(s, mu, 1);
  SynchronousElements x;
  x.dn = std::sqrt(mu / (eq.a * eq.a * eq.a)) - n_geo;
  x.ex = eq.k;
  x.ey = eq.h;
  // (i_x, i_y) = i (cos Ω, sin Ω) = (q, p) · i / tan(i/2), with i / tan(i/2) = 2 atan(t)/t, t =
  // tan(i/2).
  const double t = std::hypot(eq.p, eq.q);
  const double i_over_t = t < 1e-8 ? 2.0 * (1.0 - t * t / 3.0) : 2.0 * std::atan(t) / t;
  x.ix = eq.q * i_over_t;
  x.iy = eq.p * i_over_t;
  x.dL = wrap_angle(eq.mean_longitude - (slot_longitude + sidereal_angle));
  return x;
}

CartesianState<double> synchronous_to_cartesian(const SynchronousElements& x, double slot_longitude,
                                                double sidereal_angle, double mu, double n_geo) {
  check_finite_all(to_vector(x), "synchronous elements");
  check_finite(slot_longitude, "slot longitude");
  check_finite(sidereal_angle, "sidereal angle");
  const double n = n_geo + x.dn;
  if (!(n > 0.0)) {
    throw_input_error("dn", "mean motion n_geo + dn must be positive");
  }
  const double i = std::hypot(x.ix, x.iy);
  if (!(i < constants::pi)) {
    throw_input_error("ix, iy", "inclination |(ix, iy)| must be below pi");
  }
  // tan(i/2)/i → 1/2 (1 + i²/12) as i → 0.
  const double t_over_i = i < 1e-8 ? 0.5 * (1.0 + i * i / 12.0) : std::tan(0.5 * i) / i;
  Equinoctial eq;
  eq.retrograde_factor = 1;
  eq.a = std::cbrt(mu / (n * n));
  eq.k = x.ex;
  eq.h = x.ey;
  eq.q = x.ix * t_over_i;
  eq.p = x.iy * t_over_i;
  eq.mean_longitude = x.dL + slot_longitude + sidereal_angle;
  return equinoctial_to_cartesian(eq, mu);
}

double gmst82_ut1_equals_utc(const Epoch& epoch) {
  const auto [jd1, jd2] = epoch.jd(TimeScale::UT1, 0.0);
  return eraGmst82(jd1, jd2);
}

SynchronousElements cartesian_to_synchronous(const CartesianState<double>& s, double slot_longitude,
                                             const Epoch& epoch, double mu, double n_geo) {
  return cartesian_to_synchronous(s, slot_longitude, gmst82_ut1_equals_utc(epoch), mu, n_geo);
}

CartesianState<double> synchronous_to_cartesian(const SynchronousElements& x, double slot_longitude,
                                                const Epoch& epoch, double mu, double n_geo) {
  return synchronous_to_cartesian(x, slot_longitude, gmst82_ut1_equals_utc(epoch), mu, n_geo);
}

}  // namespace sk::orbit
