#include "sk/collocation/rational_maps.hpp"

#include <cmath>

#include "sk/core/error.hpp"

namespace sk::collocation {

std::vector<double> GridAxis::values() const {
  if (!std::isfinite(first) || !std::isfinite(last) || !std::isfinite(step) || !(step > 0.0) || !(last >= first) ||
      (last - first) / step > 1e5)
    throw InputError("rational map: a grid axis needs finite FIRST ≤ LAST, STEP > 0 and at most 100000 points");
  std::vector<double> out;
  for (long k = 0;; ++k) {
    const double v = first + static_cast<double>(k) * step;
    if (v > last + 1e-9 * step) break;
    out.push_back(v);
  }
  return out;
}

std::vector<DistanceMapCell> distance_map(double phi_a, const GridAxis& phi_i, const GridAxis& delta_omega) {
  if (!std::isfinite(phi_a)) throw InputError("rational map: phi_a must be finite");
  std::vector<DistanceMapCell> out;
  for (double pi : phi_i.values())
    for (double w : delta_omega.values()) out.push_back({pi, w, min_radial_normal_distance_rational(phi_a, pi, w).distance});
  return out;
}

std::vector<ConeMapCell> cone_map(const SensorCone& cone, double phi_a_max, const GridAxis& phi_i,
                                  const GridAxis& delta_omega) {
  if (!std::isfinite(phi_a_max) || phi_a_max < 0.0) throw InputError("rational map: phi_a_max must be finite and not negative");
  std::vector<ConeMapCell> out;
  for (double pi : phi_i.values())
    for (double w : delta_omega.values()) {
      ConeMapCell c{pi, w, !orbit_plane_clears_cone({0.0, 0.0, pi, w}, cone), {}};
      c.ends = phi_a_max > 0.0 ? cone_open_ends(-phi_a_max, phi_a_max, pi, w, cone, 5, 720) : cone_open_ends(0.0, pi, w, cone, 720);
      out.push_back(c);
    }
  return out;
}

}  // namespace sk::collocation
