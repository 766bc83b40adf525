// One AOC activation (Cavallari 2019 §2.2, §8 items 7 and 13): limit dates against closed-form
// threshold crossings, the horizon rules (frozen immutable, semi-frozen magnitude-only, propulsion
// limits on freezing, acceptance only in the orbit after the semi-frozen horizon) and the burn
// keeping the predicted deviation inside the box afterwards.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/leo/aoc_horizon.hpp"
#include "sk/leo/reference_orbit.hpp"
#include "tests/unit/leo/aoc_test_case.hpp"

namespace {

using sk::leo::test::LeoCase;
using sk::leo::test::raan_crossing_at;

using namespace sk;
using namespace sk::leo;

TEST(AocHorizon, LimitDateOfALinearDriftIsTheClosedFormCrossing) {
  // ΔΩ = x0 + ẋ τ (no curvature, no burns): |ΔΩ| reaches the threshold at (thr − x0)/ẋ; Δα at rest.
  // Tolerance 2e-3 s (the bisection's 1e-3 s).
  LeoCase s;
  DeviationModel d;
  d.raan = 1e-5;
  d.raan_rate = 1e-11;
  const auto lim = find_limit(d, {}, s.m, s.z, s.margins, 0.0, 1e7, s.T / 8);
  ASSERT_TRUE(lim.has_value());
  EXPECT_EQ(lim->type, AocManeuverType::out_of_plane);
  EXPECT_NEAR(lim->t, (3e-5 - 1e-5) / 1e-11, 2e-3);
  // Δα parabola 0.5 ẍ τ² reaching +threshold_up first: sma_up at √(2 thr/ẍ).
  DeviationModel a;
  a.alpha_acceleration = 1e-15;
  const auto up = find_limit(a, {}, s.m, s.z, s.margins, 0.0, 1e8, s.T / 8);
  ASSERT_TRUE(up.has_value());
  EXPECT_EQ(up->type, AocManeuverType::sma_up);
  EXPECT_NEAR(up->t, std::sqrt(2 * 6e-5 / 1e-15), 2e-3);
  // Drifting down: sma_down.
  a.alpha_acceleration = 0;
  a.alpha_rate = -1e-10;
  const auto down = find_limit(a, {}, s.m, s.z, s.margins, 0.0, 1e8, s.T / 8);
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->type, AocManeuverType::sma_down);
  EXPECT_NEAR(down->t, 6e-5 / 1e-10, 2e-3);
  EXPECT_FALSE(find_limit(a, {}, s.m, s.z, s.margins, 0.0, 1e5, s.T / 8).has_value());
  // Outside and moving out: the limit is now. Outside and coming back: the limit is the outward
  // crossing on the other side, (4e-5 + 3e-5)/1e-11 = 7e6 s.
  DeviationModel out;
  out.raan = 4e-5;
  out.raan_rate = 1e-11;
  EXPECT_EQ(find_limit(out, {}, s.m, s.z, s.margins, 0.0, 1e8, s.T / 8)->t, 0.0);
  out.raan_rate = -1e-11;
  EXPECT_NEAR(find_limit(out, {}, s.m, s.z, s.margins, 0.0, 1e8, s.T / 8)->t, 7e6, 2e-3);
}

TEST(AocHorizon, NewBurnOnlyInTheOrbitAfterTheSemiFrozenHorizon) {
  // Out-of-plane limit in the second orbit after the semi-frozen horizon: the last node before it
  // is one orbit too late, nothing is accepted; in the first orbit: a burn at the node t_semi, and
  // with it the predicted ΔΩ goes down to its vertex at −ΔΩ_tg_parab and back up to the threshold
  // after 2√(2(thr + tg)/ΔΩ̈) = 4.47e6 s (closed form): inside ±threshold over 4.4e6 s.
  LeoCase s;
  const double t_semi = (s.horizons.frozen_orbits + s.horizons.semi_frozen_orbits) * s.T;
  const AocActivation late = aoc_activation(raan_crossing_at(s, t_semi + 1.5 * s.T), {}, s.m, s.z, s.margins,
                                            s.horizons, {}, s.T);
  ASSERT_TRUE(late.limit.has_value());
  EXPECT_FALSE(late.accepted_new);
  EXPECT_TRUE(late.plan.empty());
  const DeviationModel d = raan_crossing_at(s, t_semi + 0.5 * s.T);
  const AocActivation now = aoc_activation(d, {}, s.m, s.z, s.margins, s.horizons, {}, s.T);
  ASSERT_TRUE(now.accepted_new);
  ASSERT_EQ(now.plan.size(), 1u);
  EXPECT_EQ(now.plan[0].type, AocManeuverType::out_of_plane);
  EXPECT_NEAR(now.plan[0].t, t_semi, 1e-6);
  EXPECT_LT(now.plan[0].dv_n, 0.0);  // ΔΩ̇ must fall: Δi of the sign of −ΔΩ̇/k_Ω−i
  double lowest = 1.0;
  for (double t = t_semi; t < t_semi + 4.4e6; t += s.T) {
    const PredictedDeviation p = predict_deviation(d, now.plan, s.m, s.z, t);
    EXPECT_LT(std::abs(p.raan), s.margins.raan_threshold + 1e-12);
    lowest = std::min(lowest, p.raan);
  }
  EXPECT_NEAR(lowest, -s.margins.raan_tg_parab, 1e-3 * s.margins.raan_tg_parab);
}

TEST(AocHorizon, FrozenImmutableSemiFrozenRescaledLimitsOnFreezing) {
  LeoCase s;
  const double t_frozen = s.horizons.frozen_orbits * s.T;
  DeviationModel d;
  d.alpha_acceleration = 1e-15;
  d.alpha = 1e-5;
  d.raan_acceleration = 2e-17;
  AocManeuver frozen{2.0 * s.T, AocManeuverType::sma_up, AocManeuverStatus::semi_frozen, 0.0, 10.0, 0.005, 0.0};
  AocManeuver semi{t_frozen + 2.3 * s.T, AocManeuverType::sma_up, AocManeuverStatus::semi_frozen, 0.0, 1.0, 0.0005, 0.0};
  AocManeuver past{-1.0, AocManeuverType::out_of_plane, AocManeuverStatus::frozen, 1e-6, 0.0, 0.0, 0.007};
  const AocActivation out = aoc_activation(d, std::vector{semi, frozen, past}, s.m, s.z, s.margins, s.horizons, {}, s.T);
  ASSERT_GE(out.plan.size(), 2u);
  // Executed burns leave the plan; the frozen one is unchanged and marked frozen.
  EXPECT_EQ(out.plan[0].t, frozen.t);
  EXPECT_EQ(out.plan[0].dv_t, frozen.dv_t);
  EXPECT_EQ(out.plan[0].status, AocManeuverStatus::frozen);
  // The semi-frozen one keeps its time and type; its magnitude is the law's at its time, recomputed
  // here from the prediction (with the frozen burn) — an independent evaluation of the same law.
  EXPECT_EQ(out.plan[1].t, semi.t);
  const PredictedDeviation p = predict_deviation(d, std::vector{out.plan[0]}, s.m, s.z, semi.t);
  const ParabolaCommand c = tangent_parabola_command(p.alpha, p.alpha_rate, d.alpha_acceleration, s.margins.alpha_tg_parab);
  EXPECT_NEAR(out.plan[1].dv_t, in_plane_burn(c.rate_change, 0.0, s.m, s.z).dv_tangential, 1e-15);
  EXPECT_NE(out.plan[1].dv_t, semi.dv_t);
  // In the first orbit after the frozen horizon the propulsion limits apply: below dv_min → dropped,
  // above dv_max → clipped with its element change.
  AocManeuver entering = semi;
  entering.t = t_frozen + 0.4 * s.T;
  const double law_dv = [&] {
    const AocActivation free = aoc_activation(d, std::vector{entering}, s.m, s.z, s.margins, s.horizons, {}, s.T);
    return free.plan.at(0).dv_t;
  }();
  const AocActivation dropped =
      aoc_activation(d, std::vector{entering}, s.m, s.z, s.margins, s.horizons, {2.0 * std::abs(law_dv), 1.0}, s.T);
  for (const AocManeuver& b : dropped.plan) EXPECT_NE(b.t, entering.t);
  const AocActivation clipped =
      aoc_activation(d, std::vector{entering}, s.m, s.z, s.margins, s.horizons, {0.0, 0.5 * std::abs(law_dv)}, s.T);
  ASSERT_FALSE(clipped.plan.empty());
  EXPECT_NEAR(std::abs(clipped.plan[0].dv_t), 0.5 * std::abs(law_dv), 1e-15);
  EXPECT_THROW(aoc_activation(d, {}, s.m, s.z, s.margins, {1, 1, 0}, {}, s.T), InputError);
}

}  // namespace
