#include "sk/tuning/aoc_tuning.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "sk/core/error.hpp"
#include "sk/sim/closed_loop.hpp"

namespace sk::tuning {

namespace {

leo::AocSettings* aoc_of(sim::Scenario& s) {
  for (auto& sat : s.satellites)
    if (auto* a = std::get_if<leo::AocSettings>(&sat.planner)) return a;
  return nullptr;
}

bool flyable(const AocMarginVector& m) {
  for (double v : m)
    if (!(v > 0.0) || !(v < 1.0)) return false;
  return m[1] < m[0] && m[4] < m[2] && m[4] < m[3];
}

double percentage(int inside, int nodes) { return nodes > 0 ? 100.0 * inside / nodes : 0.0; }

double cost_of(const AocScore& s, double dv_weight) {
  // A percentage of zero would give an infinite cost: floored at 0.01 % (the cost is then 1e4 per term).
  const auto inv = [](double pct) { return 1.0 / std::max(pct, 0.01); };
  return inv(s.s1_pct) + inv(s.s2_pct) + inv(s.s_pct) + dv_weight * s.dv;
}

// Above every flown candidate (whose cost is at most 3e4 + w ΔV) and growing with the violation,
// so that CMA-ES is led back to flyable margins.
double infeasible_cost(const AocMarginVector& m) {
  const double violation = std::max(0.0, m[1] - m[0]) + std::max(0.0, m[4] - m[2]) + std::max(0.0, m[4] - m[3]);
  return 1e5 * (1.0 + violation);
}

}  // namespace

sim::Scenario with_aoc_margins(const sim::Scenario& scenario, const AocMarginVector& m) {
  sim::Scenario s = scenario;
  leo::AocSettings* a = aoc_of(s);
  if (!a) throw InputError(scenario.source, 0, "strategy.planner", "margin tuning needs a satellite with planner = \"aoc\"");
  a->raan_threshold_fraction = m[0];
  a->raan_tg_parab_fraction = m[1];
  a->alpha_threshold_up_fraction = m[2];
  a->alpha_threshold_down_fraction = m[3];
  a->alpha_tg_parab_fraction = m[4];
  return s;
}

AocMarginVector aoc_margins_of(const sim::Scenario& scenario) {
  sim::Scenario s = scenario;
  const leo::AocSettings* a = aoc_of(s);
  if (!a) throw InputError(scenario.source, 0, "strategy.planner", "margin tuning needs a satellite with planner = \"aoc\"");
  return {a->raan_threshold_fraction, a->raan_tg_parab_fraction, a->alpha_threshold_up_fraction,
          a->alpha_threshold_down_fraction, a->alpha_tg_parab_fraction};
}

AocScore score_aoc_run(const sim::RunResults& results, double dv_weight) {
  for (const auto& sat : results.satellites) {
    if (!sat.leo) continue;
    const sim::LeoGroundTrackMetrics& l = *sat.leo;
    AocScore s;
    s.nodes = l.nodes;
    s.s1_pct = percentage(l.inside_s1, l.nodes);
    s.s2_pct = percentage(l.inside_s2, l.nodes);
    s.s_pct = percentage(l.inside_s, l.nodes);
    s.dv = sat.metrics.dv_total;
    s.cost = cost_of(s, dv_weight);
    return s;
  }
  throw InputError("margin tuning: the run has no aoc satellite (no LEO ground-track metrics)");
}

AocScore evaluate_aoc_margins(const sim::Scenario& scenario, const AocMarginVector& margins, double dv_weight) {
  if (!flyable(margins)) {
    AocScore s;
    s.feasible = false;
    s.cost = infeasible_cost(margins);
    return s;
  }
  return score_aoc_run(sim::run(with_aoc_margins(scenario, margins)), dv_weight);
}

AocTuningResult tune_aoc_margins(const sim::Scenario& scenario, const AocTuningSettings& settings) {
  if (!(settings.dv_weight >= 0.0) || !std::isfinite(settings.dv_weight))
    throw InputError("margin tuning: dv_weight must be finite and not negative");
  AocTuningResult out;
  out.start = aoc_margins_of(scenario);
  for (int i = 0; i < 5; ++i) {
    if (!(settings.lower[i] > 0.0) || !(settings.upper[i] < 1.0) || !(settings.lower[i] < settings.upper[i]))
      throw InputError(std::string("margin tuning: the bounds of ") + aoc_margin_names[i] + " must satisfy 0 < lower < upper < 1");
    if (out.start[i] < settings.lower[i] || out.start[i] > settings.upper[i])
      throw InputError(std::string("margin tuning: the scenario's ") + aoc_margin_names[i] + " lies outside the bounds");
  }
  const auto record = [&](const AocMarginVector& m, const AocScore& s) {
    ++out.runs;
    if (settings.on_evaluation) settings.on_evaluation(m, s);
  };
  out.start_score = evaluate_aoc_margins(scenario, out.start, settings.dv_weight);
  record(out.start, out.start_score);
  out.best = out.start;
  out.best_score = out.start_score;

  optim::CmaesSettings cs = settings.cmaes;
  cs.lower = std::vector<double>(settings.lower.begin(), settings.lower.end());
  cs.upper = std::vector<double>(settings.upper.begin(), settings.upper.end());
  const auto objective = [&](const std::vector<double>& x) {
    AocMarginVector m;
    std::copy(x.begin(), x.end(), m.begin());
    const AocScore s = evaluate_aoc_margins(scenario, m, settings.dv_weight);
    record(m, s);
    if (s.cost < out.best_score.cost) {
      out.best = m;
      out.best_score = s;
    }
    return s.cost;
  };
  out.cmaes = optim::cmaes_minimize(objective, std::vector<double>(out.start.begin(), out.start.end()), cs);
  return out;
}

}  // namespace sk::tuning
