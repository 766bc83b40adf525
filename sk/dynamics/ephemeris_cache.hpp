// A Sun/Moon ephemeris sampled once on a grid and interpolated (8-point Lagrange) for the force
// models: a year of GEO propagation calls the ephemeris ~10^5–10^6 times, while the Moon's geocentric
// motion (13°/day) is resolved to micrometres by nodes every 2 h (interpolation error ≈ r (ωh)^8/8!).
// The error against the wrapped ephemeris is measured in tests/unit/dynamics/test_ephemeris_cache.cpp.
#pragma once

#include <memory>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/env/ephemeris.hpp"

namespace sk {

class CachedSunMoonEphemeris : public SunMoonEphemeris {
 public:
  // Nodes every node_spacing seconds over [begin, end] plus four on either side; outside that span
  // the wrapped ephemeris is called directly.
  CachedSunMoonEphemeris(std::shared_ptr<const SunMoonEphemeris> source, const Epoch& begin,
                         const Epoch& end, double node_spacing = 7200.0);
  Vec3d sun(const Epoch& t) const override;
  Vec3d moon(const Epoch& t) const override;

 private:
  bool interpolate(const std::vector<Vec3d>& nodes, const Epoch& t, Vec3d* out) const;
  std::shared_ptr<const SunMoonEphemeris> source_;
  Epoch first_;
  double spacing_;
  std::vector<Vec3d> sun_, moon_;
};

}  // namespace sk
