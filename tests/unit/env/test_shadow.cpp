// Shadow functions: limiting cases with known answers, the partial (penumbra) case against an
// independent ray-casting integration over the solar disk, cylindrical vs conical agreement, and
// the switching functions' zeros at the ν = 1 and ν = 0 boundaries.
#include <gtest/gtest.h>

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/env/shadow.hpp"

namespace sk {
namespace {

const double au = constants::astronomical_unit;
const double re = constants::earth_radius;
const double rs = constants::sun_radius;

// Fraction of the (uniform) solar disk visible from r_sat, by casting rays from the satellite to
// a polar grid of points on the Sun's disk (the disk through the Sun's centre, perpendicular to
// the line of sight) and testing each ray against the occulting sphere. Area-weighted midpoint
// rule with n_rho × n_phi cells: independent of M&G's two-circle formula (which works with
// apparent angular radii on the sky).
double visible_fraction_by_rays(const Vec3d& r_sat, const Vec3d& r_sun, const Vec3d& body,
                                double body_radius, int n_rho, int n_phi) {
  const Vec3d los = (r_sun - r_sat).normalized();
  const Vec3d e1 = los.unitOrthogonal();
  const Vec3d e2 = los.cross(e1);
  double visible = 0.0;
  double total = 0.0;
  for (int i = 0; i < n_rho; ++i) {
    const double rho = (i + 0.5) / n_rho;
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) / n_phi * constants::two_pi;
      const Vec3d point = r_sun + rs * rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
      const Vec3d dir = (point - r_sat).normalized();
      // Ray r_sat + t·dir hits the sphere if the closest approach (t > 0) is inside it.
      const Vec3d to_body = body - r_sat;
      const double t = to_body.dot(dir);
      const bool blocked = t > 0.0 && (to_body - t * dir).norm() < body_radius;
      total += rho;
      if (!blocked) visible += rho;
    }
  }
  return visible / total;
}

// A Sun-synchronous-like geometry: Sun along +x, satellite behind the Earth at 7000 km radius.
TEST(Shadow, FullSunAndUmbra) {
  const Vec3d sun(au, 0, 0);
  EXPECT_EQ(shadow_fraction_conical(Vec3d(7000e3, 0, 0), sun), 1.0);
  EXPECT_EQ(shadow_fraction_conical(Vec3d(0, 7000e3, 0), sun), 1.0);
  EXPECT_EQ(shadow_fraction_conical(Vec3d(-7000e3, 0, 0), sun), 0.0);
  EXPECT_EQ(shadow_fraction_cylindrical(Vec3d(-7000e3, 0, 0), sun), 0.0);
  EXPECT_EQ(shadow_fraction_cylindrical(Vec3d(-7000e3, 7000e3, 0), sun), 1.0);
  EXPECT_EQ(shadow_fraction_cylindrical(Vec3d(7000e3, 1000e3, 0), sun), 1.0);
}

// Antumbra: far beyond the apex of the Earth's umbra (≈ 1.4e9 m), on the axis, the Earth covers
// an inner disk of the Sun: ν = 1 − b²/a² exactly.
TEST(Shadow, AntumbraOnAxis) {
  const Vec3d sun(au, 0, 0);
  const Vec3d sat(-3e9, 0, 0);
  const double a = std::asin(rs / (au + 3e9));
  const double b = std::asin(re / 3e9);
  EXPECT_NEAR(shadow_fraction_conical(sat, sun), 1.0 - b * b / (a * a), 1e-12);
  EXPECT_NEAR(visible_fraction_by_rays(sat, sun, Vec3d::Zero(), re, 400, 400),
              1.0 - b * b / (a * a), 2e-3);
}

// Partial eclipse across the penumbra of a GEO satellite: M&G's two-circle formula vs the ray
// integration. Tolerance 2e-3: the grid (400 × 720 cells) resolves the occulting limb to ~1/400
// of the solar radius, and the flat-disk (angular) approximation of M&G differs from the true
// geometry by O(a²) ≈ 2e-5.
TEST(Shadow, PenumbraMatchesRayIntegration) {
  const Vec3d sun(au, 0, 0);
  const double r = 42164e3;
  int partial_cases = 0;
  // Walk the satellite across the penumbra: the penumbra half-width at GEO is ≈ r·(a) ≈ 200 km,
  // centred at the distance re + ... from the axis.
  for (double y = 6.0e6; y <= 6.8e6; y += 40e3) {
    const Vec3d sat(-std::sqrt(r * r - y * y), y, 0);
    const double nu = shadow_fraction_conical(sat, sun);
    const double reference = visible_fraction_by_rays(sat, sun, Vec3d::Zero(), re, 400, 720);
    EXPECT_NEAR(nu, reference, 2e-3) << "y = " << y;
    if (nu > 0.01 && nu < 0.99) ++partial_cases;
  }
  EXPECT_GE(partial_cases, 5);  // the walk did cross the penumbra
}

// Moon shadow (solar eclipse seen from GEO): the optional occulting body.
TEST(Shadow, MoonAsOccultingBody) {
  const Vec3d sun(au, 0, 0);
  const Vec3d moon(384400e3, 0, 0);
  const double r_moon = constants::moon_radius;
  for (double y : {0.0, 1.5e6, 2.5e6, 3.5e6, 5e6}) {
    const Vec3d sat(42164e3, y, 0);  // between Earth and Moon, Moon in front of the Sun
    const double nu = shadow_fraction_conical(sat, sun, moon, r_moon);
    const double reference = visible_fraction_by_rays(sat, sun, moon, r_moon, 400, 720);
    EXPECT_NEAR(nu, reference, 2e-3) << "y = " << y;
  }
}

// Outside the penumbra the conical and cylindrical models agree (ν = 0 or 1): sample a LEO ring.
TEST(Shadow, CylindricalAgreesWithConicalOutsidePenumbra) {
  const Vec3d sun(au * std::cos(0.3), au * std::sin(0.3), 0.1 * au);
  int compared = 0;
  for (int k = 0; k < 3600; ++k) {
    const double u = k * constants::two_pi / 3600;
    const Vec3d sat(7000e3 * std::cos(u), 7000e3 * std::sin(u), 0);
    const double conical = shadow_fraction_conical(sat, sun);
    if (conical == 0.0 || conical == 1.0) {
      // Near the boundaries the cylinder lies inside the penumbra ring: skip 20 km around it.
      if (std::abs(cylindrical_switching_function(sat, sun)) < 20e3) continue;
      EXPECT_EQ(shadow_fraction_cylindrical(sat, sun), conical) << "u = " << u;
      ++compared;
    }
  }
  EXPECT_GT(compared, 3000);
}

// Switching functions: penumbra crosses zero exactly where ν leaves 1, umbra where ν reaches 0.
TEST(Shadow, SwitchingFunctionsVanishAtTheBoundaries) {
  const Vec3d sun(au, 0, 0);
  const double r = 42164e3;
  auto sat_at = [&](double y) { return Vec3d(-std::sqrt(r * r - y * y), y, 0); };
  auto bisect = [&](auto g, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (g(lo) < 0) == (g(mid) < 0) ? lo = mid : hi = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double y_pen = bisect(
      [&](double y) { return eclipse_switching_functions(sat_at(y), sun).penumbra; }, 6.0e6, 7.0e6);
  const double y_umb = bisect(
      [&](double y) { return eclipse_switching_functions(sat_at(y), sun).umbra; }, 5.5e6, 6.5e6);
  EXPECT_LT(y_umb, y_pen);
  EXPECT_EQ(shadow_fraction_conical(sat_at(y_pen + 1.0), sun), 1.0);
  EXPECT_LT(shadow_fraction_conical(sat_at(y_pen - 1.0), sun), 1.0);
  EXPECT_GT(shadow_fraction_conical(sat_at(y_pen - 1.0), sun), 1.0 - 1e-5);
  EXPECT_EQ(shadow_fraction_conical(sat_at(y_umb - 1.0), sun), 0.0);
  EXPECT_GT(shadow_fraction_conical(sat_at(y_umb + 1.0), sun), 0.0);
  EXPECT_LT(shadow_fraction_conical(sat_at(y_umb + 1.0), sun), 1e-5);
  // Cylindrical: zero at distance R_E from the axis behind the Earth.
  EXPECT_NEAR(cylindrical_switching_function(Vec3d(-7000e3, re, 0), sun), 0.0, 1e-6);
}

TEST(Shadow, RejectsNonFiniteAndInsideBody) {
  const Vec3d sun(au, 0, 0);
  EXPECT_THROW(shadow_fraction_conical(Vec3d(NAN, 0, 0), sun), NumericalError);
  EXPECT_THROW(shadow_fraction_conical(Vec3d(1e6, 0, 0), sun), NumericalError);
  EXPECT_THROW(shadow_fraction_cylindrical(Vec3d(0, 0, INFINITY), sun), NumericalError);
}

}  // namespace
}  // namespace sk
