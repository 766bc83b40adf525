// Atmosphere models against their published tables, typed here independently of the source:
// Vallado (2013) Table 8-4 and Montenbruck & Gill (2000) Table 3.8. Geodetic heights come from
// ERFA's eraGc2gd, which the tests invert with eraGd2gc (a second ERFA routine).
#include <erfa.h>
#include <erfam.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/env/atmosphere.hpp"

namespace sk {
namespace {

constexpr double km = 1e3;

Vec3d position_at_height(double longitude, double latitude, double height) {
  double xyz[3];
  EXPECT_EQ(eraGd2gc(ERFA_WGS84, longitude, latitude, height, xyz), 0);
  return Vec3d(xyz[0], xyz[1], xyz[2]);
}

// At a band's base height the model returns the tabulated density (relative 1e-12: exp(0) and a
// multiplication), and inside a band it decays with the tabulated scale height.
TEST(ExponentialAtmosphere, ReproducesValladoTable8_4) {
  struct Row {
    double h0_km, rho0, scale_km;
  };
  const Row rows[] = {{0, 1.225, 7.249},        {100, 5.297e-7, 5.877},   {150, 2.070e-9, 22.523},
                      {200, 2.789e-10, 37.105}, {350, 9.518e-12, 53.298}, {400, 3.725e-12, 58.515},
                      {500, 6.967e-13, 63.822}, {700, 3.614e-14, 88.667}, {1000, 3.019e-15, 268.0}};
  for (const Row& r : rows) {
    EXPECT_NEAR(exponential_density(r.h0_km * km) / r.rho0, 1.0, 1e-12) << r.h0_km;
    const double h = r.h0_km * km + 0.3 * r.scale_km * km;
    EXPECT_NEAR(exponential_density(h) / (r.rho0 * std::exp(-0.3)), 1.0, 1e-12) << r.h0_km;
  }
  // From a position: 400 km above the ellipsoid at 51.6° latitude.
  const Vec3d r = position_at_height(0.7, 51.6 * constants::deg, 400e3);
  EXPECT_NEAR(exponential_density_at(r) / 3.725e-12, 1.0, 1e-9);
}

// Vallado built Table 8-4 so that each band, extrapolated to the next base height, lands close to
// the next tabulated density: a check on the transcription of all 28 rows (a typo in a density or
// scale height shows as a jump of tens of percent). The worst genuine jump in the table is ~20 %.
TEST(ExponentialAtmosphere, BandsAreNearlyContinuous) {
  int n = 0;
  const ExponentialBand* t = exponential_atmosphere_table(&n);
  ASSERT_EQ(n, 28);
  for (int i = 0; i + 1 < n; ++i) {
    const double extrapolated =
        t[i].base_density *
        std::exp(-(t[i + 1].base_height - t[i].base_height) / t[i].scale_height);
    EXPECT_NEAR(extrapolated / t[i + 1].base_density, 1.0, 0.25) << t[i].base_height;
  }
}

TEST(ExponentialAtmosphere, RejectsNegativeAndNonFiniteHeights) {
  EXPECT_THROW(exponential_density(-1.0), NumericalError);
  EXPECT_THROW(exponential_density(NAN), NumericalError);
}

// Harris–Priester at table heights: cos ψ = 1 (bulge apex) gives ρ_max, cos ψ = −1 (antapex)
// gives ρ_min, for n = 2 and 6. Values from M&G Table 3.8 in g/km³ (1 g/km³ = 1e-12 kg/m³).
TEST(HarrisPriester, ReproducesTable3_8AtApexAndAntapex) {
  struct Node {
    double h_km, rho_min, rho_max;
  };
  const Node nodes[] = {{120, 24900.0, 24900.0},  {200, 255.7, 316.2},      {300, 17.08, 35.26},
                        {400, 2.249, 7.492},      {500, 0.3916, 2.042},     {600, 0.08070, 0.6390},
                        {800, 0.007069, 0.08059}, {1000, 0.001150, 0.01810}};
  for (const Node& nd : nodes) {
    for (double n : {2.0, 6.0}) {
      EXPECT_NEAR(harris_priester_density(nd.h_km * km, 1.0, n) / (nd.rho_max * 1e-12), 1.0, 1e-12)
          << nd.h_km;
      EXPECT_NEAR(harris_priester_density(nd.h_km * km, -1.0, n) / (nd.rho_min * 1e-12), 1.0, 1e-12)
          << nd.h_km;
    }
  }
}

// Between nodes the interpolation is exponential (M&G eq. 3.101): the geometric mean of the two
// bracketing densities at mid-height; at ψ = 90°, cos^n(ψ/2) = 2^(−n/2).
TEST(HarrisPriester, ExponentialInterpolationAndBulgeFactor) {
  const double rho_min = std::sqrt(2.249 * 1.558) * 1e-12;  // 400 and 420 km
  const double rho_max = std::sqrt(7.492 * 5.684) * 1e-12;
  for (double n : {2.0, 6.0}) {
    const double expected = rho_min + (rho_max - rho_min) * std::pow(2.0, -n / 2.0);
    EXPECT_NEAR(harris_priester_density(410 * km, 0.0, n) / expected, 1.0, 1e-12);
  }
  EXPECT_EQ(harris_priester_density(1000.5 * km, 0.3, 2.0), 0.0);
  EXPECT_THROW(harris_priester_density(99 * km, 0.3, 2.0), NumericalError);
}

// The bulge apex trails the Sun by 30° in right ascension: with the Sun on the equator at RA 0, a
// satellite at RA +30° in the equator sees ρ_max, one at RA 210° sees ρ_min.
TEST(HarrisPriester, BulgeLagsTheSunBy30Degrees) {
  const Vec3d sun(constants::astronomical_unit, 0, 0);
  const double deg = constants::deg;
  const double r = constants::wgs84_a + 400e3;  // equator: geodetic height 400 km exactly
  const Vec3d apex(r * std::cos(30 * deg), r * std::sin(30 * deg), 0);
  const Vec3d antapex = -apex;
  EXPECT_NEAR(harris_priester_density(apex, sun, 2.0) / 7.492e-12, 1.0, 1e-9);
  EXPECT_NEAR(harris_priester_density(antapex, sun, 6.0) / 2.249e-12, 1.0, 1e-9);
}

}  // namespace
}  // namespace sk
