// Offline tuning of the LEO control margins by CMA-ES (Cavallari 2019 §3.9): the five margins
// ΔΩ_threshold, ΔΩ_tg_parab, Δα_threshold_up, Δα_threshold_down, Δα_tg_parab (fractions of the
// cross-track and in-track boxes, Tables 2.1 and 2.2) are searched within bounds; each evaluation
// is one closed-loop run of the scenario (sk/sim/closed_loop.hpp) and is scored by
//   f = Σ_j 1/%_j + w_ΔV ΔV,
// the sum over the in-track S1 and S2 and the cross-track S percentages of the nodes inside (the
// thesis's f_o1,2 = Σ 1/percentage with equal weights) plus a small weight on the total ΔV (m/s).
// The thesis also weighs the maximum deviations (its k3, k4); they are left out here (a choice).
// A candidate whose tangent parabola is not inside its threshold (tg_parab ≥ threshold) cannot be
// flown by the laws (2.24, 2.32): it is scored by a penalty above any flown candidate.
// The optimiser is sk/optim/cmaes (Hansen 2016).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "sk/optim/cmaes.hpp"
#include "sk/sim/results.hpp"
#include "sk/sim/scenario.hpp"

namespace sk::tuning {

// The margins in the order of leo::AocSettings' fields.
using AocMarginVector = std::array<double, 5>;
inline constexpr std::array<const char*, 5> aoc_margin_names = {
    "raan_threshold", "raan_tg_parab", "alpha_threshold_up", "alpha_threshold_down", "alpha_tg_parab"};

struct AocScore {
  double s1_pct = 0.0, s2_pct = 0.0, s_pct = 0.0;  // % of the scored nodes inside
  double dv = 0.0;                                 // m/s
  int nodes = 0;
  bool feasible = true;  // the margins could be flown
  double cost = 0.0;
};

struct AocTuningSettings {
  // The reduced domain (the thesis's): bounds of each margin, fractions of the box.
  AocMarginVector lower = {0.55, 0.2, 0.55, 0.55, 0.2};
  AocMarginVector upper = {0.95, 0.8, 0.95, 0.95, 0.8};
  double dv_weight = 1e-3;  // per m/s: ΔV counts less than a percentage point (§3.9: k5 smaller)
  optim::CmaesSettings cmaes;  // bounds are set from lower/upper; sigma0 in fractions of the box
  // Called after each evaluation (margins, score); for logs.
  std::function<void(const AocMarginVector&, const AocScore&)> on_evaluation;
};

struct AocTuningResult {
  AocMarginVector start{}, best{};
  AocScore start_score, best_score;
  optim::CmaesResult cmaes;
  int runs = 0;  // closed-loop runs, the start's included
};

// The scenario with its (single) aoc satellite's margins replaced. Throws InputError when the
// scenario has no aoc satellite.
sim::Scenario with_aoc_margins(const sim::Scenario& scenario, const AocMarginVector& margins);
AocMarginVector aoc_margins_of(const sim::Scenario& scenario);

// The score of one run's first aoc satellite (its LEO metrics and ΔV).
AocScore score_aoc_run(const sim::RunResults& results, double dv_weight);

// Runs the scenario with these margins and scores it (an infeasible candidate is not run).
AocScore evaluate_aoc_margins(const sim::Scenario& scenario, const AocMarginVector& margins, double dv_weight);

// CMA-ES from the scenario's own margins, within the settings' bounds. Throws InputError when the
// start lies outside the bounds or the scenario has no aoc satellite.
AocTuningResult tune_aoc_margins(const sim::Scenario& scenario, const AocTuningSettings& settings = {});

}  // namespace sk::tuning
