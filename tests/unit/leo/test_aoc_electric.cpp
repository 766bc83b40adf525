// Electric AOC manoeuvres (Cavallari 2019 §2.3; digest §8 item 10): the arc efficiency against a
// quadrature of the thrust's effect, the arc width, burn time and propellant against the rocket
// equation, the spreading rule, and one activation with electric propulsion against the impulsive
// law evaluated independently.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/leo/aoc_electric.hpp"
#include "sk/leo/aoc_horizon.hpp"
#include "sk/leo/reference_orbit.hpp"
#include "tests/unit/leo/aoc_test_case.hpp"

namespace {

using sk::leo::test::LeoCase;
using sk::leo::test::raan_crossing_at;

using namespace sk;
using namespace sk::leo;

TEST(AocElectric, ArcEfficiencyIsTheQuadratureOfTheThrustEffect) {
  // A thrust spread evenly over α ∈ [a0, a1] moves Δi (normal thrust, ∝ cos α) or Δe along the
  // optimal direction (tangential, ∝ cos(α − α_opt)) by the mean of cos over the arc: Simpson's rule
  // on 2000 intervals (error < 1e-12) against the closed form.
  for (const auto& [a0, a1] : std::vector<std::pair<double, double>>{{-0.3, 0.3}, {-1.2, 0.4}, {0.1, 2.5}, {-3.0, 3.0}}) {
    const int n = 2000;
    const double h = (a1 - a0) / n;
    double sum = std::cos(a0) + std::cos(a1);
    for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * std::cos(a0 + k * h);
    EXPECT_NEAR(arc_efficiency(a0, a1), sum * h / 3.0 / (a1 - a0), 1e-12);
  }
  EXPECT_NEAR(arc_efficiency(-0.5, 0.5), std::sin(0.5) / 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(arc_efficiency(0.2, 0.2), std::cos(0.2));
  EXPECT_THROW(arc_efficiency(std::nan(""), 1.0), InputError);
}

TEST(AocElectric, ArcHalfWidth) {
  EXPECT_NEAR(arc_half_width(2.0 / constants::pi), 0.5 * constants::pi, 1e-13);  // sin(π/2)/(π/2)
  for (double rho : {0.999, 0.95, 0.9, 0.5, 0.05}) {
    const double phi = arc_half_width(rho);
    EXPECT_NEAR(std::sin(phi) / phi, rho, 1e-13) << rho;
  }
  EXPECT_EQ(arc_half_width(1.0), 0.0);
  EXPECT_THROW(arc_half_width(0.0), InputError);
  EXPECT_THROW(arc_half_width(1.1), InputError);
}

TEST(AocElectric, BurnTimeAndPropellant) {
  EXPECT_DOUBLE_EQ(electric_burn_time(1000.0, 0.1, 0.1), 1000.0);
  // Rocket equation: Δm = m0 (1 − e^{−x}) = m0 x (1 − x/2) + m0 x³/6 − …, x = ΔV/(g0 Isp) = 1.36e-4:
  // the series to second order, tolerance 1e-9 kg (the cubic term is 2.1e-10 kg).
  const double m0 = 500.0, dv = 2.0, isp = 1500.0, c = 9.80665 * isp;
  EXPECT_NEAR(electric_propellant_mass(m0, dv, isp), m0 * dv / c * (1.0 - 0.5 * dv / c), 1e-9);
  EXPECT_NEAR(electric_propellant_mass(m0, 1e4, isp), m0 * (1.0 - std::exp(-1e4 / c)), 1e-9);
  EXPECT_THROW(electric_burn_time(0.0, 1.0, 1.0), InputError);
  EXPECT_THROW(electric_burn_time(1.0, -1.0, 1.0), InputError);
  EXPECT_THROW(electric_propellant_mass(1.0, 1.0, 0.0), InputError);
  // One slot: F·duration/m0, clipped to dv_max, 0 below dv_min.
  EXPECT_DOUBLE_EQ(achievable_dv(1000.0, 100.0, 0.05, 0.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(achievable_dv(1000.0, 100.0, 0.05, 0.0, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(achievable_dv(1000.0, 100.0, 0.05, 0.6, 1.0), 0.0);
}

TEST(AocElectric, SpreadsOverRankedSlotsUntilMetOrOut) {
  const std::vector<double> caps{0.3, 0.3, 0.3};
  EXPECT_EQ(spread_over_slots(0.7, caps), (std::vector<double>{0.3, 0.3, 0.7 - 0.6}));
  EXPECT_EQ(spread_over_slots(1.0, caps), (std::vector<double>{0.3, 0.3, 0.3}));  // slots run out
  EXPECT_EQ(spread_over_slots(0.2, caps), (std::vector<double>{0.2, 0.0, 0.0}));
  EXPECT_THROW(spread_over_slots(std::nan(""), caps), InputError);
}

// The impulsive out-of-plane law at t (no other burns), evaluated here from its parts.
OutOfPlaneBurn law_at(const LeoCase& s, const DeviationModel& d, double t) {
  const PredictedDeviation p = predict_deviation(d, {}, s.m, s.z, t);
  const ParabolaCommand c = tangent_parabola_command(p.raan, p.raan_rate, d.raan_acceleration, s.margins.raan_tg_parab);
  return out_of_plane_burn(c.rate_change, s.m, s.z);
}

TEST(AocElectric, OutOfPlaneBurnCostsOneOverRhoAndIsSpreadBackToTheAcceptanceOrbit) {
  LeoCase s;
  const double t_semi = (s.horizons.frozen_orbits + s.horizons.semi_frozen_orbits) * s.T;
  AocPropulsion elec;
  elec.efficiency = 0.8;
  // Limit in the first orbit after the semi-frozen horizon, slots unbounded: the impulsive burn's
  // Δi at the node t_semi for ΔV_N/ρ̂.
  const DeviationModel now = raan_crossing_at(s, t_semi + 0.5 * s.T);
  const AocActivation a = aoc_activation(now, {}, s.m, s.z, s.margins, s.horizons, elec, s.T);
  ASSERT_EQ(a.plan.size(), 1u);
  const OutOfPlaneBurn imp = law_at(s, now, t_semi);
  EXPECT_NEAR(a.plan[0].t, t_semi, 1e-6);
  EXPECT_NEAR(a.plan[0].delta_i, imp.delta_i, 1e-15);
  EXPECT_NEAR(a.plan[0].dv_n, imp.dv_normal / 0.8, 1e-12);
  // Limit in the second orbit: ΔV_best at the node t_semi + T. With unbounded slots that one slot
  // takes it all, nothing in the acceptance orbit: nothing accepted (recomputed next time).
  const DeviationModel late = raan_crossing_at(s, t_semi + 1.5 * s.T);
  EXPECT_FALSE(aoc_activation(late, {}, s.m, s.z, s.margins, s.horizons, elec, s.T).accepted_new);
  // Slots taking 60 % of ΔV_best each: 60 % at t_semi + T (discarded), the 40 % left at t_semi.
  const OutOfPlaneBurn best = law_at(s, late, t_semi + s.T);
  const double dv_best = std::abs(best.dv_normal) / 0.8;
  elec.slot_dv_n = 0.6 * dv_best;
  const AocActivation spread = aoc_activation(late, {}, s.m, s.z, s.margins, s.horizons, elec, s.T);
  ASSERT_TRUE(spread.accepted_new);
  ASSERT_EQ(spread.plan.size(), 1u);
  EXPECT_NEAR(spread.plan[0].t, t_semi, 1e-6);
  EXPECT_NEAR(std::abs(spread.plan[0].dv_n), 0.4 * dv_best, 1e-12);
  EXPECT_NEAR(spread.plan[0].delta_i, 0.4 * best.delta_i, 1e-15);
  // Chemical: nothing in that case (the limit is one orbit too far).
  EXPECT_FALSE(aoc_activation(late, {}, s.m, s.z, s.margins, s.horizons, {}, s.T).accepted_new);
}

TEST(AocElectric, SmaBurnIsNotScaledButCappedPerSlot) {
  // Δα parabola reaching +threshold_up in the acceptance orbit: an sma-up burn whose Δa the arc
  // does not degrade (ΔV_elec = ΔV_imp); a slot cap of half of it halves ΔV and Δa.
  LeoCase s;
  const double t_semi = (s.horizons.frozen_orbits + s.horizons.semi_frozen_orbits) * s.T;
  DeviationModel d;
  d.alpha_acceleration = 1e-15;
  const double t_cross = t_semi + 0.7 * s.T;
  d.alpha = s.margins.alpha_threshold_up - 0.5 * d.alpha_acceleration * t_cross * t_cross;
  const AocActivation chem = aoc_activation(d, {}, s.m, s.z, s.margins, s.horizons, {}, s.T);
  ASSERT_TRUE(chem.accepted_new);
  AocPropulsion elec;
  elec.efficiency = 0.8;
  const AocActivation e = aoc_activation(d, {}, s.m, s.z, s.margins, s.horizons, elec, s.T);
  ASSERT_EQ(e.plan.size(), 1u);
  EXPECT_DOUBLE_EQ(e.plan[0].dv_t, chem.plan[0].dv_t);
  EXPECT_DOUBLE_EQ(e.plan[0].delta_a, chem.plan[0].delta_a);
  elec.slot_dv_t = 0.5 * std::abs(chem.plan[0].dv_t);
  const AocActivation capped = aoc_activation(d, {}, s.m, s.z, s.margins, s.horizons, elec, s.T);
  ASSERT_EQ(capped.plan.size(), 1u);
  EXPECT_NEAR(capped.plan[0].dv_t, 0.5 * chem.plan[0].dv_t, 1e-15);
  EXPECT_NEAR(capped.plan[0].delta_a, 0.5 * chem.plan[0].delta_a, 1e-12);
}

}  // namespace
