// Impulsive-to-finite conversion (de Bruijn 2017 §4.3.3). Truths: the burn-duration formulas m Δv / F and
// the rocket equation; and the finite/impulsive equivalence of the linearised Gauss equations
// (de Bruijn 2017 eq. 2.11), whose integral over a constant-thrust arc centred on the impulse has the
// closed form Δe_finite = Δe_impulse · 2 sin(Δα/2)/Δα, Δn_finite = Δn_impulse.
#include <gtest/gtest.h>

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/maneuver/burn.hpp"

namespace sk::maneuver {
namespace {

using constants::deg;

const double n_geo = constants::earth_rotation_rate;
const double a_geo = std::cbrt(constants::gm_earth / (n_geo * n_geo));

// Rates of (Δn, e_x, e_y, i_x, i_y, ΔL) for an RTN acceleration u at slot right ascension α,
// de Bruijn 2017 eq. (2.11) (written out here, independently of any library code).
Vec6d linear_gauss_rates(double alpha, const Vec3d& u) {
  const double k = 1.0 / (n_geo * a_geo);
  Vec6d x;
  x << k * (-3.0 * n_geo * u.y()),
      k * (std::sin(alpha) * u.x() + 2.0 * std::cos(alpha) * u.y()),
      k * (-std::cos(alpha) * u.x() + 2.0 * std::sin(alpha) * u.y()),
      k * std::cos(alpha) * u.z(), k * std::sin(alpha) * u.z(), k * (-2.0 * u.x());
  return x;
}

// Integral of the rates over the finite burn by composite Simpson with 2000 panels (error ~1e-13
// relative for these smooth integrands), α(t) = α_c + n (t − t_c).
Vec6d finite_burn_element_change(const Burn& burn, const Epoch& alpha_epoch, double alpha_at_epoch,
                                 double mass) {
  const int panels = 2000;
  const double h = burn.duration / panels;
  const double t0 = burn.start - alpha_epoch;
  const Vec3d u = burn.direction_rtn * burn.thrust / mass;
  Vec6d sum = Vec6d::Zero();
  for (int k = 0; k <= panels; ++k) {
    const double w = (k == 0 || k == panels) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += w * linear_gauss_rates(alpha_at_epoch + n_geo * (t0 + k * h), u);
  }
  return sum * h / 3.0;
}

TEST(Burn, DurationWithoutMassDepletionIsMassTimesDeltaVOverThrust) {
  EXPECT_DOUBLE_EQ(burn_duration(1.0, 10.0, 3000.0, 290.0, false), 300.0);
}

TEST(Burn, DurationWithMassDepletionFollowsTheRocketEquation) {
  // Tsiolkovsky: Δv = c ln(m0/m1), t = (m0 − m1) c / F.
  const double c = 290.0 * constants::standard_gravity;
  const double m0 = 3000.0, dv = 2.0, thrust = 10.0;
  const double m1 = m0 / std::exp(dv / c);
  EXPECT_NEAR(burn_duration(dv, thrust, m0, 290.0, true), (m0 - m1) * c / thrust, 1e-9);
  // shorter than the constant-mass value by x/2 − x²/6 + O(x³), x = Δv/c (series of
  // 1 − (1 − e^−x)/x); the x³/24 remainder is 1e-11 here.
  const double ratio = burn_duration(dv, thrust, m0, 290.0, true) / (m0 * dv / thrust);
  const double x = dv / c;
  EXPECT_NEAR(1.0 - ratio, x / 2.0 - x * x / 6.0, 1e-10);
}

TEST(Burn, FiniteBurnIsCentredOnTheImpulse) {
  const ThrusterLayout ref = reference_layout(10.0, 0.1, 290.0);
  const Epoch t = Epoch::from_calendar(2010, 3, 2, 6, 0, 0.0);
  const auto burn = finite_burn_from_impulse({ref.index_of(ThrusterRole::east), t, 0.5, BurnPurpose::east_west}, ref, 3000.0, false);
  ASSERT_TRUE(burn.has_value());
  EXPECT_DOUBLE_EQ(burn->duration, 150.0);
  EXPECT_NEAR(burn->centre() - t, 0.0, 1e-6);
  EXPECT_EQ(burn->thruster_name, "E");
  EXPECT_EQ(burn->direction_rtn, Vec3d(0, 1, 0));
}

TEST(Burn, BurnsBelowMinimumOnTimeAreDropped) {
  const ThrusterLayout ref = reference_layout(10.0, 0.1, 290.0);
  const Epoch t = Epoch::from_calendar(2010, 3, 2, 6, 0, 0.0);
  // 0.1 s at 10 N on 3000 kg is 0.333 mm/s; 0.3 mm/s is below, 0.34 mm/s above.
  EXPECT_FALSE(finite_burn_from_impulse({0, t, 0.0003, BurnPurpose::other}, ref, 3000.0, false).has_value());
  EXPECT_TRUE(finite_burn_from_impulse({0, t, 0.00034, BurnPurpose::other}, ref, 3000.0, false).has_value());
  const ManeuverPlan plan =
      finite_plan_from_impulses({{0, t + 3600.0, 0.5, BurnPurpose::other}, {2, t, 0.0003, BurnPurpose::other}}, ref, 3000.0, false);
  EXPECT_EQ(plan.burns.size(), 1u);
  EXPECT_EQ(plan.dropped.size(), 1u);
}

TEST(Burn, RejectsBadImpulses) {
  const ThrusterLayout ref = reference_layout(10.0, 0.1, 290.0);
  const Epoch t;
  EXPECT_THROW(finite_burn_from_impulse({0, t, -1.0, BurnPurpose::other}, ref, 3000.0, false), InputError);
  EXPECT_THROW(finite_burn_from_impulse({0, t, std::nan(""), BurnPurpose::other}, ref, 3000.0, false), InputError);
  EXPECT_THROW(finite_burn_from_impulse({7, t, 1.0, BurnPurpose::other}, ref, 3000.0, false), InputError);
  EXPECT_THROW(finite_burn_from_impulse({0, t, 1.0, BurnPurpose::other}, ref, 0.0, false), InputError);
  // two 300 s burns 100 s apart overlap
  EXPECT_THROW(finite_plan_from_impulses({{0, t, 1.0, BurnPurpose::other}, {2, t + 100.0, 1.0, BurnPurpose::other}}, ref, 3000.0,
                                         false),
               Error);
}

// The finite burn centred on the impulse gives the same Δn (hence Δa) exactly and the same Δe,
// Δi to second order in the burn arc: relative deficit (Δα − 2 sin(Δα/2))/Δα, eq. (4.56).
TEST(Burn, FiniteBurnMatchesImpulseToSecondOrderInTheArc) {
  const double mass = 3000.0;
  const Epoch alpha_epoch = Epoch::from_calendar(2010, 3, 1, 10, 0, 0.0);
  const double alpha0 = 40.0 * deg;
  for (double thrust : {10.0, 0.08}) {
    const ThrusterLayout ref = reference_layout(thrust, 0.1, 290.0);
    for (const ThrusterRole role : {ThrusterRole::east, ThrusterRole::north}) {
      const int j = ref.index_of(role);
      const double dv = 1.5;
      const Epoch t_impulse = alpha_epoch + 20000.0;
      const double alpha_c = alpha0 + n_geo * 20000.0;
      const Burn burn = *finite_burn_from_impulse({j, t_impulse, dv, BurnPurpose::other}, ref, mass, false);
      const Vec6d finite = finite_burn_element_change(burn, alpha_epoch, alpha0, mass);
      const Vec6d impulse = linear_gauss_rates(alpha_c, ref.thrusters[static_cast<std::size_t>(j)].direction_rtn * dv);
      const double arc = n_geo * burn.duration;
      const double sinc = 2.0 * std::sin(0.5 * arc) / arc;
      // closed form of the integral: periodic rows scaled by sinc, secular rows unchanged
      for (int row : {1, 2, 3, 4}) {
        EXPECT_NEAR(finite(row), impulse(row) * sinc, 1e-12 * std::abs(impulse.norm()) + 1e-16)
            << to_string(role) << " row " << row;
      }
      EXPECT_NEAR(finite(0), impulse(0), 1e-12 * std::abs(impulse(0)) + 1e-20);
      // and the library's eq. (4.56) is that deficit
      const double periodic_norm = impulse.segment<4>(1).norm();
      EXPECT_NEAR((periodic_norm - finite.segment<4>(1).norm()) / periodic_norm,
                  finite_burn_realisation_error(arc), 1e-9);
      // second order: deficit ≈ Δα²/24
      EXPECT_NEAR(finite_burn_realisation_error(arc), arc * arc / 24.0, std::pow(arc, 4) / 1000.0);
    }
  }
}

// de Bruijn 2017 §4.3.3 quotes "< 0.023 %" at 1080 s and about 0.1 % at 2160 s (Fig. 4.2). Its own
// eq. (4.56) gives 0.0258 % and 0.1033 % (series Δα²/24 − Δα⁴/1920, Δα = n Δt: 2.5841e-4 and
// 1.03340e-3, by hand). We implement the equation and record the 0.023 % figure as an erratum of
// the text (it corresponds to Δt ≈ 1019 s), see docs/notes/geo.md.
TEST(Burn, RealisationErrorFollowsEquation456) {
  EXPECT_NEAR(finite_burn_realisation_error(n_geo * 1080.0), 2.5841e-4, 1e-8);
  EXPECT_NEAR(finite_burn_realisation_error(n_geo * 2160.0), 1.03340e-3, 1e-8);
}

// What remains of a plan at an epoch: at constant thrust Δv = F t / m, so the remainder of a burn
// under way carries the fraction of its Δv its remaining time is of its duration (by hand:
// 600 s left of 1000 s, 0.3 of 0.5 m/s); burns over (to the microsecond) or starting at or after
// the horizon are left out, the order is kept.
TEST(Burn, RemainingBurnsCutTheOneUnderWay) {
  const Epoch t0 = Epoch::from_calendar(2023, 1, 1, 0, 0, 0.0);
  auto burn = [&](double start, double duration, double dv) {
    Burn b;
    b.start = t0 + start;
    b.duration = duration;
    b.delta_v = dv;
    b.thrust = 0.1;
    return b;
  };
  const std::vector<Burn> plan = {burn(0.0, 100.0, 0.05), burn(500.0, 1000.0, 0.5), burn(2000.0, 10.0, 0.01),
                                  burn(5000.0, 10.0, 0.01)};
  const auto left = burns_remaining(plan, t0 + 900.0, t0 + 5000.0);
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].start, t0 + 900.0);
  EXPECT_DOUBLE_EQ(left[0].duration, 600.0);
  EXPECT_DOUBLE_EQ(left[0].delta_v, 0.3);
  EXPECT_EQ(left[0].end(), plan[1].end());
  EXPECT_EQ(left[1].start, plan[2].start);
  EXPECT_DOUBLE_EQ(left[1].delta_v, 0.01);
  // without a horizon the last burn stays; a burn ending at the epoch is over
  EXPECT_EQ(burns_remaining(plan, t0 + 900.0).size(), 3u);
  EXPECT_EQ(burns_remaining(plan, t0 + 100.0).size(), 3u);
  EXPECT_TRUE(burns_remaining(plan, t0 + 6000.0).empty());
}

}  // namespace
}  // namespace sk::maneuver
