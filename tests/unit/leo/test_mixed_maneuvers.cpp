// The construction of one impulsive mixed manoeuvre (Cavallari 2019 chapter 3; digest §8 item 11):
// the induced tangential ΔV against vis-viva on a Cartesian state, and the clipping rule.
#include <gtest/gtest.h>

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/leo/mixed_maneuvers.hpp"

namespace {

using namespace sk;
using namespace sk::leo;
constexpr double deg = constants::deg;
constexpr double mu = 3.986004418e14;

TEST(MixedManeuver, InducedTangentialDvIsTheSpeedGainOfANormalBurn) {
  // A circular orbit of radius r: a normal impulse ΔV_N leaves r and raises the speed to
  // √(V0² + ΔV_N²); vis-viva then gives the new a, and Δa ≈ 2a ΔV_T,induced/V0 to first order in it.
  const double r = 6378137.0 + 800e3, v0 = std::sqrt(mu / r);
  for (double dvn : {0.01, 0.5, 5.0}) {
    const double v = std::hypot(v0, dvn);
    EXPECT_NEAR(induced_tangential_dv(v0, dvn), v - v0, 1e-12 * v0);
    const double a_new = 1.0 / (2.0 / r - v * v / mu);
    const double dvt = induced_tangential_dv(v0, dvn);
    // Vis-viva: a_new − r = r x/(1 − x), x = (ΔV_N/V0)², against 2r ΔV_T/V0 = 2r(√(1 + x) − 1):
    // they differ by (5/4) r x² + O(x³); tolerance 2 r x² plus 1e-8 m of rounding in a_new − r.
    const double x = (dvn / v0) * (dvn / v0);
    EXPECT_NEAR(a_new - r, 2.0 * r * dvt / v0, 2.0 * r * x * x + 1e-8);
  }
  EXPECT_DOUBLE_EQ(induced_tangential_dv(v0, -0.5), induced_tangential_dv(v0, 0.5));
  EXPECT_THROW(induced_tangential_dv(0.0, 1.0), InputError);
}

TEST(MixedManeuver, ClippingToPropulsionAndGlare) {
  // min(√(ΔV_max² − ΔV_N²), |ΔV_N| tan γ): the glare bound binds at small γ, the propulsion one at
  // large γ; none is left when |ΔV_N| ≥ ΔV_max.
  EXPECT_NEAR(mixed_tangential_limit(0.3, 1.0, 10.0 * deg), 0.3 * std::tan(10.0 * deg), 1e-15);
  EXPECT_NEAR(mixed_tangential_limit(-0.8, 1.0, 45.0 * deg), 0.6, 1e-15);
  EXPECT_EQ(mixed_tangential_limit(1.0, 1.0, 45.0 * deg), 0.0);
  EXPECT_EQ(mixed_tangential_limit(0.5, 1.0, 0.0), 0.0);
  EXPECT_THROW(mixed_tangential_limit(0.5, 1.0, 50.0 * deg), InputError);
}

TEST(MixedManeuver, AcceptedOnlyForAPositiveTangentialPartWithinTheLimit) {
  const double v0 = 7450.0, dvn = 0.4;
  const double induced = induced_tangential_dv(v0, dvn);  // 1.07e-5 m/s
  // Required 0.05 m/s: ΔV_T = 0.05 − induced, within 0.4 tan 20° = 0.146: mixed.
  const auto m = mixed_burn(v0, dvn, 0.05, 1.0, 20.0 * deg, 0.0);
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->dv_t, 0.05 - induced, 1e-15);
  EXPECT_EQ(m->dv_n, dvn);
  // ΔV_N < 0 uses γ−: 0 here, so nothing.
  EXPECT_FALSE(mixed_burn(v0, -dvn, 0.05, 1.0, 20.0 * deg, 0.0).has_value());
  // Required below the induced part (the normal burn already raises a enough), or sma-down: no.
  EXPECT_FALSE(mixed_burn(v0, dvn, 0.5 * induced, 1.0, 20.0 * deg, 20.0 * deg).has_value());
  EXPECT_FALSE(mixed_burn(v0, dvn, -0.05, 1.0, 20.0 * deg, 20.0 * deg).has_value());
  // Beyond the glare bound: no.
  EXPECT_FALSE(mixed_burn(v0, dvn, 0.2, 1.0, 20.0 * deg, 20.0 * deg).has_value());
}

}  // namespace
