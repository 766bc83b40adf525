#include "sk/orbit/kepler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/orbit/errors.hpp"

namespace sk::orbit {

double e_minus_sin_e(double E) {
  if (std::abs(E) >= 1.0) return E - std::sin(E);  // no cancellation beyond 1 rad
  // E³/3! − E⁵/5! + ... ; ten terms leave a remainder below E²¹/21! ≈ 2e-20 · E³/6 for |E| < 1.
  const double E2 = E * E;
  double term = E * E2 / 6.0;
  double sum = term;
  for (int k = 2; k <= 10; ++k) {
    term *= -E2 / ((2.0 * k) * (2.0 * k + 1.0));
    sum += term;
  }
  return sum;
}

double mean_from_eccentric(double E, double e) { return (1.0 - e) * E + e * e_minus_sin_e(E); }

double eccentric_from_mean(double mean_anomaly, double e) {
  if (!(e >= 0.0 && e < 1.0)) {
    throw_input_error(
        "eccentricity",
        "Kepler's equation for elliptic orbits needs 0 <= e < 1, got " + std::to_string(e));
  }
  check_finite(mean_anomaly, "mean anomaly");
  if (e == 0.0) return mean_anomaly;

  // Reduce to m in [0, π]: E(−m) = −E(m) and E(m + 2πk) = E(m) + 2πk.
  const double m_reduced = std::remainder(mean_anomaly, constants::two_pi);
  const double whole_revolutions = mean_anomaly - m_reduced;
  const double sign = m_reduced < 0.0 ? -1.0 : 1.0;
  const double m = std::abs(m_reduced);
  if (m == 0.0) return mean_anomaly;

  // E − m = e sin E ∈ [0, e] on [0, π]: f(E) = E − e sin E − m changes sign on [m, min(m+e, π)].
  double lo = m;
  double hi = std::min(m + e, constants::pi);

  // Mikkola's cubic starter; s = z − α/z rewritten as 2β/(z² + α + α²/z²) to avoid cancellation.
  const double d = 4.0 * e + 0.5;
  const double alpha = (1.0 - e) / d;
  const double beta = 0.5 * m / d;
  const double z = std::cbrt(beta + std::sqrt(beta * beta + alpha * alpha * alpha));
  double s = 2.0 * beta / (z * z + alpha + alpha * alpha / (z * z));
  s -= 0.078 * std::pow(s, 5) / (1.0 + e);
  double E = std::clamp(m + e * (3.0 * s - 4.0 * s * s * s), lo, hi);

  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double f = (1.0 - e) * E + e * e_minus_sin_e(E) - m;
    if (f == 0.0) break;
    if (f < 0.0) {
      lo = E;
    } else {
      hi = E;
    }
    const double half_sin = std::sin(0.5 * E);
    const double fp = (1.0 - e) + 2.0 * e * half_sin * half_sin;  // 1 − e cos E, no cancellation
    const double fpp = e * std::sin(E);
    const double step = -f / (fp - 0.5 * f * fpp / fp);  // Halley
    double E_next = E + step;
    if (!(E_next >= lo && E_next <= hi)) E_next = 0.5 * (lo + hi);  // safeguard: bisect
    const bool converged = std::abs(E_next - E) <= 2.0 * eps * E_next || hi - lo <= 2.0 * eps * hi;
    E = E_next;
    if (converged) break;
  }
  return whole_revolutions + sign * E;
}

}  // namespace sk::orbit
