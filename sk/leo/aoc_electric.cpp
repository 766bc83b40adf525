#include "sk/leo/aoc_electric.hpp"

#include <algorithm>
#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::leo {

double arc_efficiency(double a0, double a1) {
  if (!std::isfinite(a0) || !std::isfinite(a1)) throw InputError("electric arc: non-finite arc bounds");
  const double w = a1 - a0;
  if (std::abs(w) < 1e-8) return std::cos(0.5 * (a0 + a1));  // the limit: the derivative of sin
  return (std::sin(a1) - std::sin(a0)) / w;
}

double arc_half_width(double rho) {
  if (!(rho > 0.0 && rho <= 1.0)) throw InputError("electric arc: the efficiency ρ̂ must lie in (0, 1]");
  if (rho == 1.0) return 0.0;
  // f(φ) = sin φ/φ − ρ̂ decreases on (0, π); start from the series sin φ/φ ≈ 1 − φ²/6.
  double phi = std::min(std::sqrt(6.0 * (1.0 - rho)), constants::pi - 1e-6);
  for (int k = 0; k < 100; ++k) {
    const double f = std::sin(phi) / phi - rho;
    const double df = (phi * std::cos(phi) - std::sin(phi)) / (phi * phi);
    double next = phi - f / df;
    if (!(next > 0.0 && next < constants::pi)) next = 0.5 * (phi + (next <= 0.0 ? 0.0 : constants::pi));
    const bool done = std::abs(next - phi) < 1e-14;
    phi = next;
    if (done) break;
  }
  return phi;
}

double electric_burn_time(double mass, double dv, double thrust) {
  if (!(mass > 0.0) || !(thrust > 0.0) || !(dv >= 0.0) || !std::isfinite(mass * dv * thrust))
    throw InputError("electric burn: mass and thrust must be positive, ΔV non-negative");
  return mass * dv / thrust;
}

double electric_propellant_mass(double mass, double dv, double isp) {
  if (!(mass > 0.0) || !(isp > 0.0) || !(dv >= 0.0) || !std::isfinite(mass * dv * isp))
    throw InputError("electric burn: mass and Isp must be positive, ΔV non-negative");
  return mass * -std::expm1(-dv / (constants::standard_gravity * isp));
}

double achievable_dv(double duration, double mass, double thrust, double dv_min, double dv_max) {
  if (!(duration >= 0.0) || !(mass > 0.0) || !(thrust > 0.0) || !std::isfinite(duration * mass * thrust))
    throw InputError("electric slot: duration ≥ 0, mass and thrust > 0 required");
  const double dv = std::min(thrust * duration / mass, dv_max);
  return dv < dv_min ? 0.0 : dv;
}

std::vector<double> spread_over_slots(double dv_best, std::span<const double> achievable) {
  if (!(dv_best >= 0.0) || !std::isfinite(dv_best)) throw InputError("electric spread: ΔV must be finite and ≥ 0");
  std::vector<double> out(achievable.size(), 0.0);
  double left = dv_best;
  for (std::size_t k = 0; k < achievable.size() && left > 0.0; ++k) {
    out[k] = std::min(std::max(achievable[k], 0.0), left);
    left -= out[k];
  }
  return out;
}

}  // namespace sk::leo
