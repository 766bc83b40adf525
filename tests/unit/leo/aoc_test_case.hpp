// The AOC case the activation tests share (Cavallari 2019 §2.2): a 385-revolutions-in-27-days
// reference on the EGM96 zonals, its mean elements at the epoch and nodal period, project margins
// and horizons, and a ΔΩ deviation model whose threshold crossing falls at a chosen time.
#pragma once

#include "sk/leo/aoc_horizon.hpp"
#include "sk/leo/reference_orbit.hpp"

namespace sk::leo::test {

struct LeoCase {
  ZonalHarmonics z = egm96_zonal_harmonics();
  ReferenceOrbit ref = [this] {
    ReferenceOrbitSettings s;
    s.cycle = {385, 27};
    return ReferenceOrbit(s, z);
  }();
  CircularElements m = ref.mean_at_epoch();
  double T = ref.nodal_period();
  AocMargins margins{3e-5, 2e-5, 6e-5, 6e-5, 4e-5};
  AocHorizons horizons{4, 3, 40};
};

// A ΔΩ model with curvature ΔΩ̈ > 0 whose threshold crossing falls at `t_cross`.
inline DeviationModel raan_crossing_at(const LeoCase& s, double t_cross) {
  DeviationModel d;
  d.raan_acceleration = 2e-17;
  d.raan_rate = 2e-11;
  d.raan = s.margins.raan_threshold - d.raan_rate * t_cross - 0.5 * d.raan_acceleration * t_cross * t_cross;
  return d;
}

}  // namespace sk::leo::test
