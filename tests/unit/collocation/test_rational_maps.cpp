// The rational maps of de Bruijn 2017 Figs. 3.3/3.4 and 3.11–3.14 (sk/collocation/rational_maps):
// the distance map at φ_a = 0 against the closed form (3.22) with δe = 1, δi = φ_i (a second formula,
// not the quartic the map uses), and the cone map's φ_L = 0 column, from the plane test (3.50),
// against its open ends (both 0 exactly when the centred orbit violates).
#include <gtest/gtest.h>

#include <cmath>

#include "sk/collocation/rational_maps.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace {

using namespace sk::collocation;
using sk::constants::deg;

TEST(RationalMaps, DistanceMapAtZeroPhiAIsTheClosedForm) {
  const auto cells = distance_map(0.0, {0.1, 2.0, 0.1}, {-180.0 * deg, 180.0 * deg, 10.0 * deg});
  ASSERT_EQ(cells.size(), 20u * 37u);
  for (const auto& c : cells)
    EXPECT_NEAR(c.distance, min_radial_normal_distance_closed_form(1.0, 1.0, c.phi_i, c.delta_omega), 1e-9)
        << c.phi_i << " " << c.delta_omega;
}

TEST(RationalMaps, ConeMapViolationAtZeroMatchesItsOpenEnds) {
  const auto cells = cone_map(earth_sensor_table_3_1(), 0.0, {0.2, 2.0, 0.3}, {-180.0 * deg, 180.0 * deg, 15.0 * deg});
  int violated = 0;
  for (const auto& c : cells) {
    if (c.violated_at_zero) {
      ++violated;
      EXPECT_EQ(c.ends.positive, 0.0);
      EXPECT_EQ(c.ends.negative, 0.0);
    } else {
      EXPECT_TRUE(c.ends.positive > 0.0 && c.ends.negative < 0.0) << c.phi_i << " " << c.delta_omega;
    }
  }
  EXPECT_GT(violated, 0);
  EXPECT_LT(violated, static_cast<int>(cells.size()));
}

TEST(RationalMaps, RefusesBadAxes) {
  EXPECT_THROW(distance_map(0.0, {1.0, 0.5, 0.1}, {0.0, 1.0, 0.1}), sk::InputError);
  EXPECT_THROW(distance_map(0.0, {0.0, 1.0, 0.0}, {0.0, 1.0, 0.1}), sk::InputError);
  EXPECT_THROW(distance_map(0.0, {0.0, 1.0, 1e-9}, {0.0, 1.0, 0.1}), sk::InputError);
  EXPECT_THROW(distance_map(std::nan(""), {0.0, 1.0, 0.1}, {0.0, 1.0, 0.1}), sk::InputError);
}

}  // namespace
