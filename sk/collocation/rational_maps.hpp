// Maps over the rational plane (φ_i, δω) of de Bruijn 2017 §3.3–§3.4, written as CSV grids by
// `stationkeep collocation map`: the non-dimensional minimum radial–normal distance ρ_min/(aδe) at a
// given φ_a (Figs. 3.3/3.4: (3.42)–(3.43)), and the sensor-cone open ends in φ_L (Figs. 3.11–3.14,
// Problem 3.5 at one φ_a, Problem 3.6 over |φ_a| ≤ φ_a,max) with the orbit-plane test (3.50) at
// φ_L = 0; Figs. 3.17–3.21 are these maps for the design example's sensors.
#pragma once

#include <vector>

#include "sk/collocation/sensor_cones.hpp"

namespace sk::collocation {

struct GridAxis {
  double first = 0.0, last = 0.0, step = 0.0;
  std::vector<double> values() const;  // first, first + step, … ≤ last (+1e-9 step)
};

struct DistanceMapCell {
  double phi_i = 0.0, delta_omega = 0.0;  // rad
  double distance = 0.0;                  // ρ_min / (aδe)
};
std::vector<DistanceMapCell> distance_map(double phi_a, const GridAxis& phi_i, const GridAxis& delta_omega);

struct ConeMapCell {
  double phi_i = 0.0, delta_omega = 0.0;  // rad
  bool violated_at_zero = false;          // (3.50) fails: the centred orbit enters the cone
  ConeOpenEnds ends;                      // ±∞ when that direction never violates
};
// phi_a_max = 0: Problem 3.5 at φ_a = 0; otherwise Problem 3.6 over [−phi_a_max, phi_a_max].
std::vector<ConeMapCell> cone_map(const SensorCone& cone, double phi_a_max, const GridAxis& phi_i,
                                  const GridAxis& delta_omega);

}  // namespace sk::collocation
