// Atmospheric density for LEO drag: the piecewise exponential model of Vallado, "Fundamentals of
// Astrodynamics and Applications" (4th ed. 2013) Table 8-4, and the Harris–Priester model with the
// diurnal bulge, Montenbruck & Gill, "Satellite Orbits" (2000) §3.5.2 eqs. 3.99–3.103, Table 3.8
// (mean solar activity). Heights are geodetic heights above the WGS-84 ellipsoid.
#pragma once

#include "sk/core/types.hpp"

namespace sk {

// Geodetic height (m) of a position given in Earth-fixed axes — or in any axes whose z axis is the
// Earth's rotation axis, since the height does not depend on the rotation about z. WGS-84,
// through ERFA's eraGc2gd.
double geodetic_height(const Vec3d& r);

// Vallado Table 8-4: ρ = ρ0 exp(−(h − h0)/H) with (h0, ρ0, H) of the band containing h; above
// 1000 km the last band continues. Throws NumericalError for h < 0 or non-finite h. kg/m³.
double exponential_density(double height);
// Same, from a position (Earth-fixed or inertial axes, see geodetic_height), m → kg/m³.
double exponential_density_at(const Vec3d& r);

// Harris–Priester: ρ = ρ_min(h) + (ρ_max(h) − ρ_min(h)) cos^n(ψ/2), where ψ is the angle between
// the satellite and the apex of the diurnal bulge, which lags the Sun by 30° in right ascension;
// ρ_min and ρ_max are interpolated exponentially between the table heights. r and r_sun in the same
// true-of-date (or, to ~0.3° in the bulge direction, GCRF) inertial axes, metres. n = 2 for
// low-inclination and 6 for polar orbits (M&G). Returns 0 above 1000 km (the table's top, M&G's
// convention); throws NumericalError below 100 km, where the table ends.
double harris_priester_density(const Vec3d& r, const Vec3d& r_sun, double cos_power_n = 2.0);

// Density from the height and the bulge factor cos ψ directly (for tests and for callers that
// already have them).
double harris_priester_density(double height, double cos_psi, double cos_power_n);

// The table nodes of Table 3.8 (for tests and documentation): height m, ρ_min, ρ_max kg/m³.
struct HarrisPriesterNode {
  double height;
  double rho_min;
  double rho_max;
};
const HarrisPriesterNode* harris_priester_table(int* count);

// The bands of Vallado Table 8-4: base height m, base density kg/m³, scale height m.
struct ExponentialBand {
  double base_height;
  double base_density;
  double scale_height;
};
const ExponentialBand* exponential_atmosphere_table(int* count);

}  // namespace sk
