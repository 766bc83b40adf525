// Anomalies of the elliptic two-body orbit and Kepler's equation M = E − e sin E, solved for every
// 0 ≤ e < 1 (Mikkola 1987 cubic starter, Celest. Mech. 40:329, then Halley steps kept inside the
// bracket [M, M + e]; E − sin E by its series near E = 0 so that M ≈ 0, e → 1 keeps full accuracy).
// True ↔ eccentric uses the half-angle-free identity ν − E = 2 atan(β sin ν / (1 + β cos ν)),
// β = e / (1 + √(1 − e²)) (Broucke & Cefola 1973), which keeps the revolution count.
#pragma once

#include <cmath>

#include "sk/orbit/scalar.hpp"

namespace sk::orbit {

// E from the true anomaly ν (same revolution), elliptic: 0 ≤ e < 1.
template <class T>
T eccentric_from_true(const T& true_anomaly, const T& e) {
  using std::atan;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T beta = e / (1.0 + sqrt(1.0 - e * e));
  return true_anomaly - 2.0 * atan(beta * sin(true_anomaly) / (1.0 + beta * cos(true_anomaly)));
}

// ν from the eccentric anomaly E (same revolution), elliptic: 0 ≤ e < 1.
template <class T>
T true_from_eccentric(const T& E, const T& e) {
  using std::atan;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T beta = e / (1.0 + sqrt(1.0 - e * e));
  return E + 2.0 * atan(beta * sin(E) / (1.0 - beta * cos(E)));
}

// Kepler's equation, forward direction.
template <class T>
T mean_from_eccentric(const T& E, const T& e) {
  using std::sin;
  return E - e * sin(E);
}

// E − sin E without cancellation near E = 0 (series for |E| < 1).
double e_minus_sin_e(double E);

// The double version evaluates (1 − e) E + e (E − sin E), accurate also for e → 1 and small E.
double mean_from_eccentric(double E, double e);

// Solves M = E − e sin E for E (double). Keeps the revolution count: E − M is in [−e, e].
// Throws InputError for e outside [0, 1) and NumericalError for a non-finite M.
double eccentric_from_mean(double mean_anomaly, double e);

// Newton iterations on a generic scalar type, started from a converged double solution of the
// constant part (E_start = eccentric_from_mean(constant_part(M), constant_part(e))). For the DA
// type each iteration doubles the number of correct Taylor orders, so iterations ≥ log2(order) + 1.
template <class T>
T eccentric_from_mean_refine(const T& mean_anomaly, const T& e, double E_start, int iterations) {
  using std::cos;
  using std::sin;
  T E = mean_anomaly + (E_start - constant_part(mean_anomaly));
  for (int k = 0; k < iterations; ++k) {
    E = E - (E - e * sin(E) - mean_anomaly) / (1.0 - e * cos(E));
  }
  return E;
}

inline double true_from_mean(double mean_anomaly, double e) {
  return true_from_eccentric(eccentric_from_mean(mean_anomaly, e), e);
}

inline double mean_from_true(double true_anomaly, double e) {
  return mean_from_eccentric(eccentric_from_true(true_anomaly, e), e);
}

}  // namespace sk::orbit
