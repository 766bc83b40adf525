// One year of GEO propagation (EGM96 10×10, Sun, Moon from DE405, SRP with conical eclipses) with
// the RK7(8) tolerance whose accuracy (< 1 m after a year) is checked by
// tests/validation/propagation_geo_accuracy_slow.cpp. Setup (files, caches) is outside the timing.
#include <benchmark/benchmark.h>

#include "../tests/validation/propagation_geo_benchmark_config.hpp"

namespace {

void BM_GeoYearFullForceModel(benchmark::State& state) {
  const sk::bench_config::GeoYear g = sk::bench_config::make_geo_year(SK_SHARED_DATA_DIR);
  const auto settings = sk::bench_config::benchmark_integrator();
  long steps = 0, evaluations = 0;
  for (auto _ : state) {
    const auto r = sk::propagate::propagate(g.dynamics, settings, g.request);
    benchmark::DoNotOptimize(r.final_state.state);
    steps = r.steps;
    evaluations = r.evaluations;
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["evaluations"] = static_cast<double>(evaluations);
}
BENCHMARK(BM_GeoYearFullForceModel)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SetupGeoYear(benchmark::State& state) {
  for (auto _ : state) {
    auto g = sk::bench_config::make_geo_year(SK_SHARED_DATA_DIR);
    benchmark::DoNotOptimize(g.request.initial_state);
  }
}
BENCHMARK(BM_SetupGeoYear)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
