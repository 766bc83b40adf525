// Wall time of the default `stationkeep run`: one year of conventional GEO station keeping (truth
// RK4 at 108 s with EGM96 10×10, Sun, Moon, SRP with eclipses; RK78 predictions for the planner).
#include <benchmark/benchmark.h>

#include "sk/io/geo_scenario.hpp"
#include "sk/sim/geo_simulation.hpp"

static void BM_GeoDefaultYear(benchmark::State& state) {
  const sk::sim::GeoScenario scenario = sk::io::default_geo_scenario();
  for (auto _ : state) {
    const auto r = sk::sim::run_simulation(scenario);
    benchmark::DoNotOptimize(r.metrics.dv_total);
    state.counters["truth_evals"] = static_cast<double>(r.truth_evaluations);
    state.counters["prediction_evals"] = static_cast<double>(r.prediction_evaluations);
  }
}
BENCHMARK(BM_GeoDefaultYear)->Unit(benchmark::kSecond)->Iterations(3);

static void BM_GeoFourteenDays(benchmark::State& state) {
  sk::sim::GeoScenario scenario = sk::io::default_geo_scenario();
  scenario.duration = 14 * 86400.0;
  for (auto _ : state) benchmark::DoNotOptimize(sk::sim::run_simulation(scenario).metrics.dv_total);
}
BENCHMARK(BM_GeoFourteenDays)->Unit(benchmark::kMillisecond);
