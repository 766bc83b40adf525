// The fuel-optimal arc of Carcano 2022 ch. 4 and its DA map (issue #13 items 5, 6, 8): one FOP solve
// (continuation + bang-bang shoot), the order-k map build, and the β study of §4.4 (100 starts of
// the first cycle corrected by the order-k map; with and without flying the 100 arcs). The cycle is
// that of tests/validation/da_fop_beta_study.cpp. Results in docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include "sk/geo/da_fop_map.hpp"
#include "sk/geo/da_fuel_optimal.hpp"
#include "sk/geo/da_model.hpp"
#include "sk/geo/da_shooting.hpp"
#include "sk/geo/da_targets.hpp"

namespace {

using namespace sk;
using namespace sk::geo;

struct Setup {
  Epoch t0 = Epoch::from_calendar(2023, 1, 1);
  SeedModel m = make_seed_model(SeedModelParameters{}, t0);
  double tc = 0.0;
  Vec6d target, start;
  EopArc eop;
  FopArc ref;
  std::vector<SeedModel> models;
  std::vector<Vec6d> starts;
  Setup() {
    const SeedBox box;
    const double fd = 20.689 * 86400.0;
    target = optimise_target(m, box, 0.0, fd, analytic_target(m, box, 1.0)).state;
    tc = fd / m.time_unit();
    start = seed_free_drift(m, 0.0, tc, target, step_count(fd, 3600.0));
    eop = solve_eop_shooting(m, tc, 86400.0, start, target, 3000.0);
    ref = solve_fop(m, tc, 86400.0, start, target, 3000.0, eop.costate0);
    for (int i = 0; i < 100; ++i) {
      SeedModelParameters p;
      p.reflectivity = 1.0 + i / 99.0;
      models.push_back(make_seed_model(p, t0));
      starts.push_back(seed_free_drift(models.back(), 0.0, tc, target, step_count(fd, 3600.0)));
    }
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void FopSolveOneCycle(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) {
    const FopArc a = solve_fop(s.m, s.tc, 86400.0, s.start, s.target, 3000.0, s.eop.costate0);
    benchmark::DoNotOptimize(a.costate0);
  }
}
BENCHMARK(FopSolveOneCycle)->Unit(benchmark::kMillisecond);

void FopMapBuild(benchmark::State& state) {
  const Setup& s = setup();
  const int order = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const FopMap map = build_fop_map(s.m, s.ref, s.tc, 86400.0, s.start, 3000.0, order);
    benchmark::DoNotOptimize(map.costate_law);
  }
}
BENCHMARK(FopMapBuild)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The β study's corrections: 100 evaluations of the order-k map (costates and switching times).
void FopBetaStudyCorrections(benchmark::State& state) {
  const Setup& s = setup();
  const FopMap map = build_fop_map(s.m, s.ref, s.tc, 86400.0, s.start, 3000.0, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (const Vec6d& x : s.starts) {
      const FopMapSolution sol = evaluate_fop_map(map, x, s.target);
      benchmark::DoNotOptimize(sol.costate0);
    }
  }
}
BENCHMARK(FopBetaStudyCorrections)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The same with the 100 bang-bang arcs flown (each β's model).
void FopBetaStudyWithArcs(benchmark::State& state) {
  const Setup& s = setup();
  const FopMap map = build_fop_map(s.m, s.ref, s.tc, 86400.0, s.start, 3000.0, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (std::size_t i = 0; i < s.starts.size(); ++i) {
      const FopMapSolution sol = evaluate_fop_map(map, s.starts[i], s.target);
      const FopArc a = propagate_fop_bang_bang(s.models[i], s.tc, 86400.0, s.starts[i], sol.costate0,
                                               sol.mass_costate0, s.target, 3000.0);
      benchmark::DoNotOptimize(a.final_state);
    }
  }
}
BENCHMARK(FopBetaStudyWithArcs)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
