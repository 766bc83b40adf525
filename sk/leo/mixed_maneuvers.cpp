#include "sk/leo/mixed_maneuvers.hpp"

#include <algorithm>
#include <cmath>

#include "sk/core/error.hpp"
#include "sk/leo/slots.hpp"

namespace sk::leo {

double induced_tangential_dv(double v0, double dv_n) {
  if (!std::isfinite(v0) || !std::isfinite(dv_n) || !(v0 > 0.0))
    throw InputError("mixed manoeuvre: the guidance speed must be positive and ΔV_N finite");
  // √(V0² + ΔV_N²) − V0 without cancellation.
  return dv_n * dv_n / (std::hypot(v0, dv_n) + v0);
}

double mixed_tangential_limit(double dv_n, double dv_max, double gamma) {
  if (!std::isfinite(dv_n) || !(dv_max >= 0.0) || !(gamma >= 0.0 && gamma <= max_mixed_tilt))
    throw InputError("mixed manoeuvre: ΔV_max ≥ 0, ΔV_N finite and the tilt in [0, 45] deg required");
  const double n = std::abs(dv_n);
  if (n >= dv_max) return 0.0;
  return std::min(std::sqrt(dv_max * dv_max - n * n), n * std::tan(gamma));
}

std::optional<MixedBurn> mixed_burn(double v0, double dv_n, double dv_t_required, double dv_max, double gamma_plus,
                                    double gamma_minus) {
  if (!std::isfinite(dv_t_required)) throw InputError("mixed manoeuvre: the required ΔV_T must be finite");
  const double dv_t = dv_t_required - induced_tangential_dv(v0, dv_n);
  const double limit = mixed_tangential_limit(dv_n, dv_max, dv_n >= 0.0 ? gamma_plus : gamma_minus);
  if (!(dv_t > 0.0) || dv_t > limit) return std::nullopt;
  return MixedBurn{dv_t, dv_n};
}

}  // namespace sk::leo
