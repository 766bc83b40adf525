// Dani 2022 §4.3.3 / Table 4.4: the numerical GEO station-keeping target (maximum residence time of
// the day-averaged longitude in the window under the J2/J22 EOE model) against the analytical one
// (Table 4.3) and against the thesis's own numerical target, a = 42 167.18 km, l = 358.87°: the
// longitude is reproduced, the semi-major axis is not (see below).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../unit/cam/geo_case.hpp"
#include "sk/cam/geo_cam.hpp"
#include "sk/cam/geo_target.hpp"
#include "sk/core/constants.hpp"

namespace sk::cam {
namespace {

TEST(CamGeoNumericalTarget, Table44LongitudeAndTheJ2ShiftedSemiMajorAxis) {
  GeoModel m;
  const GeoCamCase c = make_geo_case(make_problem(test::geo_case_geometry(), 1e-6), m, 358.61 * constants::deg);
  const GeoNumericalTarget t = geo_numerical_target(c);
  const double a_num = t.target(0) * m.length_unit() / 1e3, l_num = t.target(5) / constants::deg + 360.0;
  const double a_an = c.target(0) * m.length_unit() / 1e3;
  std::printf("numerical target a = %.3f km, l = %.4f deg, residence %.2f d; analytical a = %.3f km (residence %.2f d in this model)\n",
              a_num, l_num, t.residence_s / 86400.0, a_an, t.analytical_residence_s / 86400.0);
  // The numerical target is at least as good as the analytical one in the model it is optimised in.
  EXPECT_GE(t.residence_s, t.analytical_residence_s);
  // Table 4.4: l = 358.87° (0.01° from the analytical 358.86°): reproduced to 0.02°.
  EXPECT_NEAR(l_num, 358.87, 0.02);
  // The residence time is Soop's ballistic cycle T = 4 sqrt(δ/(2A)) ≈ 72 days (test_geo_target).
  const GeoAnalyticalTarget an = geo_analytical_target(358.61 * constants::deg, 0.5 * constants::deg, m.target_constants());
  EXPECT_NEAR(t.residence_s / an.cycle_s, 1.0, 0.02);
  // a: this model puts the numerical target 2.11 km above the analytical one, the J2 shift of the
  // drift-free semi-major axis, 2 J2 (R/a)² a = 2.09 km (l̇_J2 = 3 n J2 (R/a)² cancelled by
  // −(3/2)(n/a) Δa), which the Keplerian analytical target ignores. Dani 2022 Table 4.4 prints
  // 42 167.18 km, only 0.84 km above: NOT reproduced (1.26 km apart). The thesis does not give its
  // J2 value or say whether its EOE are mean or osculating; see docs/models.md.
  const double shift_j2 = 2.0 * m.j2 * std::pow(m.earth_radius_m / m.length_unit(), 2) * m.length_unit() / 1e3;
  EXPECT_NEAR(a_num - a_an, shift_j2, 0.05);
  RecordProperty("table_4_4_a_difference_km", std::to_string(a_num - 42167.18));
}

}  // namespace
}  // namespace sk::cam
