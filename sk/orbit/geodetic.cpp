#include <erfa.h>
#include <erfam.h>

#include <cmath>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/orbit/errors.hpp"
#include "sk/orbit/spherical.hpp"

namespace sk::orbit {

Geodetic ecef_to_geodetic(const Vec3d& r_ecef) {
  check_finite_all(r_ecef, "Earth-fixed position");
  double xyz[3] = {r_ecef(0), r_ecef(1), r_ecef(2)};
  Geodetic g;
  const int status = eraGc2gd(ERFA_WGS84, xyz, &g.lon, &g.lat, &g.height);
  if (status != 0) {
    throw NumericalError("eraGc2gd failed with status " + std::to_string(status));
  }
  return g;
}

Vec3d geodetic_to_ecef(const Geodetic& g) {
  check_finite(g.lon, "geodetic longitude");
  check_finite(g.lat, "geodetic latitude");
  check_finite(g.height, "geodetic height");
  if (!(std::abs(g.lat) <= 0.5 * constants::pi)) {
    throw_input_error("latitude", "geodetic latitude must lie in [-pi/2, pi/2]");
  }
  double xyz[3];
  const int status = eraGd2gc(ERFA_WGS84, g.lon, g.lat, g.height, xyz);
  if (status == -2) {
    throw_input_error("height", "height too far below the ellipsoid");
  }
  if (status != 0) {
    throw NumericalError("eraGd2gc failed with status " + std::to_string(status));
  }
  return {xyz[0], xyz[1], xyz[2]};
}

}  // namespace sk::orbit
