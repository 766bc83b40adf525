// Eclipse geometry for solar radiation pressure: the fraction ν of the solar disk visible from the
// satellite behind a spherical occulting body (Earth or Moon), cylindrical and conical (umbra +
// penumbra) models after Montenbruck & Gill, "Satellite Orbits" (2000) §3.4.2 eqs. 3.79–3.87, and
// smooth switching functions whose zeros are the shadow boundaries, for event location.
#pragma once

#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"

namespace sk {

// Cylindrical shadow: ν = 0 when the satellite is behind the body (r·ŝ < 0) and closer than the
// body radius to the Sun–body axis, else 1. Vectors geocentric, metres.
double shadow_fraction_cylindrical(const Vec3d& r_sat, const Vec3d& r_sun,
                                   double body_radius = constants::earth_radius);

// Conical shadow with penumbra: ν ∈ [0, 1] (1 = full Sun, 0 = umbra, 1 − b²/a² in the antumbra).
// r_sat, r_sun and r_occulting_body share one origin (geocentric); for the Earth's shadow leave
// r_occulting_body = 0. The solar disk is uniform (no limb darkening), as in M&G.
double shadow_fraction_conical(const Vec3d& r_sat, const Vec3d& r_sun,
                               const Vec3d& r_occulting_body = Vec3d::Zero(),
                               double body_radius = constants::earth_radius,
                               double sun_radius = constants::sun_radius);

// Angular quantities seen from the satellite (M&G eqs. 3.83–3.85), radians.
struct ShadowGeometry {
  double sun_apparent_radius = 0.0;   // a
  double body_apparent_radius = 0.0;  // b
  double separation = 0.0;            // c, angle between the body and Sun centres
};
ShadowGeometry shadow_geometry(const Vec3d& r_sat, const Vec3d& r_sun,
                               const Vec3d& r_occulting_body = Vec3d::Zero(),
                               double body_radius = constants::earth_radius,
                               double sun_radius = constants::sun_radius);

// Switching functions for event location, radians; both are smooth (C∞ where c > 0) in the
// satellite position and the Sun position.
//   penumbra = c − (a + b): > 0 in full Sun, crosses zero at penumbra entry/exit;
//   umbra    = c − (b − a): < 0 in the umbra, crosses zero at umbra entry/exit
// (when b < a there is no umbra; umbra < 0 then marks the antumbra).
struct EclipseSwitching {
  double penumbra = 0.0;
  double umbra = 0.0;
};
EclipseSwitching eclipse_switching_functions(const Vec3d& r_sat, const Vec3d& r_sun,
                                             const Vec3d& r_occulting_body = Vec3d::Zero(),
                                             double body_radius = constants::earth_radius,
                                             double sun_radius = constants::sun_radius);

// Cylindrical switching function, metres: distance from the shadow cylinder's surface,
// ρ − R where ρ is the distance from the Sun–body axis when behind the body (r·ŝ < 0), and |r| − R
// on the sunward side (continuous at r·ŝ = 0). Negative exactly when ν_cyl = 0.
double cylindrical_switching_function(const Vec3d& r_sat, const Vec3d& r_sun,
                                      double body_radius = constants::earth_radius);

}  // namespace sk
