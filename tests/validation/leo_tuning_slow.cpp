// CMA-ES tuning of the AOC control margins (Cavallari 2019 §3.9; sk/tuning/aoc_tuning.hpp) on a
// short horizon: mission B1 (examples/leo-b1.toml) for 30 days, CMA-ES (Hansen 2016) with λ = 6
// for 4 generations within the reduced domain. What is asserted, each of which could be false:
//  - the tuned margins lie inside the bounds and can be flown (tg_parab < threshold);
//  - the tuned cost is not above the start's (the start is scored first: the tuner returns the
//    best it has run), and the cost is Σ 1/% + w ΔV of the run's own metrics;
//  - the best candidate re-run alone gives the same score (the closed loop is deterministic; the
//    tuner's bookkeeping is checked against a fresh run, outside the optimiser);
//  - with the same seed the tuning is repeated exactly (first two generations).
// Slow: 25 closed-loop runs of 30 days (≈ 0.7 s CPU each).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sk/core/error.hpp"
#include "sk/io/scenario.hpp"
#include "sk/tuning/aoc_tuning.hpp"

namespace {

using namespace sk;

sim::Scenario leo_b1() {
  std::ifstream in(std::string(SK_SOURCE_DIR) + "/examples/leo-b1.toml");
  std::ostringstream s;
  s << in.rdbuf();
  return io::parse_scenario(s.str(), std::string(SK_SOURCE_DIR) + "/examples/leo-b1.toml");
}

TEST(LeoAocTuning, ShortHorizonCmaesImprovesTheMarginsWithinTheBounds) {
  const sim::Scenario s = leo_b1();
  tuning::AocTuningSettings ts;
  ts.cmaes.population = 6;
  ts.cmaes.max_evaluations = 24;
  ts.cmaes.sigma0 = 0.08;
  ts.cmaes.seed = 3;
  ts.on_evaluation = [](const tuning::AocMarginVector& m, const tuning::AocScore& sc) {
    std::printf("margins %.3f %.3f %.3f %.3f %.3f: S1 %.1f%% S2 %.1f%% S %.1f%% dv %.3f m/s cost %.5f%s\n", m[0], m[1], m[2],
                m[3], m[4], sc.s1_pct, sc.s2_pct, sc.s_pct, sc.dv, sc.cost, sc.feasible ? "" : " (not flyable)");
  };
  const tuning::AocTuningResult r = tuning::tune_aoc_margins(s, ts);
  EXPECT_EQ(r.runs, 25);
  EXPECT_LE(r.best_score.cost, r.start_score.cost);
  EXPECT_TRUE(r.best_score.feasible);
  for (int i = 0; i < 5; ++i) {
    EXPECT_GE(r.best[i], ts.lower[i]);
    EXPECT_LE(r.best[i], ts.upper[i]);
  }
  EXPECT_LT(r.best[1], r.best[0]);
  EXPECT_LT(r.best[4], std::min(r.best[2], r.best[3]));
  const tuning::AocScore again = tuning::evaluate_aoc_margins(s, r.best, ts.dv_weight);
  EXPECT_DOUBLE_EQ(again.cost, r.best_score.cost);
  EXPECT_DOUBLE_EQ(again.s1_pct, r.best_score.s1_pct);
  EXPECT_NEAR(again.cost, 1 / again.s1_pct + 1 / again.s2_pct + 1 / again.s_pct + ts.dv_weight * again.dv, 1e-12);
  std::printf("start cost %.5f (S1 %.1f%%), tuned cost %.5f (S1 %.1f%%, S2 %.1f%%, S %.1f%%, dv %.3f m/s)\n", r.start_score.cost,
              r.start_score.s1_pct, r.best_score.cost, r.best_score.s1_pct, r.best_score.s2_pct, r.best_score.s_pct,
              r.best_score.dv);
  // Deterministic with the seed.
  ts.cmaes.max_evaluations = 12;
  ts.on_evaluation = nullptr;
  const tuning::AocTuningResult a = tuning::tune_aoc_margins(s, ts), b = tuning::tune_aoc_margins(s, ts);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.cmaes.evaluations, b.cmaes.evaluations);
}

TEST(LeoAocTuning, RefusesBadBoundsAndScenariosWithoutAoc) {
  const sim::Scenario s = leo_b1();
  tuning::AocTuningSettings ts;
  ts.lower[0] = 0.85;  // the scenario's 0.8 is outside
  try {
    (void)tuning::tune_aoc_margins(s, ts);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "margin tuning: the scenario's raan_threshold lies outside the bounds");
  }
  ts = {};
  ts.upper[4] = 1.2;
  EXPECT_THROW((void)tuning::tune_aoc_margins(s, ts), InputError);
  ts = {};
  ts.dv_weight = std::nan("");
  EXPECT_THROW((void)tuning::tune_aoc_margins(s, ts), InputError);
  // An infeasible candidate is scored without a run, above any flown one.
  const tuning::AocScore bad = tuning::evaluate_aoc_margins(s, {0.6, 0.7, 0.8, 0.8, 0.5}, 1e-3);
  EXPECT_FALSE(bad.feasible);
  EXPECT_GT(bad.cost, 3e4);
}

}  // namespace
