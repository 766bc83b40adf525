// Solid-Earth tides (IERS 2010 step 1), the drift models of Cavallari 2019 ch. 6 and CMA-ES
// (Hansen 2016): what one call costs. Recorded in docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "sk/dynamics/dynamics.hpp"
#include "sk/dynamics/solid_earth_tides.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/leo/drift_models.hpp"
#include "sk/optim/cmaes.hpp"

namespace {

using namespace sk;

const Epoch kT0 = Epoch::from_calendar(2019, 3, 1);

void BM_TideCoefficients(benchmark::State& state) {
  auto eph = make_meeus_ephemeris();
  const Vec3d s = eph->sun(kT0), m = eph->moon(kT0);
  for (auto _ : state) benchmark::DoNotOptimize(solid_earth_tide_coefficients(s, m));
}
BENCHMARK(BM_TideCoefficients);

// One acceleration of the tide force in a propagation (coefficients and field each call).
void BM_TideAcceleration(benchmark::State& state) {
  Dynamics d;
  d.reference_epoch = kT0;
  d.earth_rotation = std::make_shared<const EarthRotation>(kT0 - 86400.0, kT0 + 86400.0, nullptr);
  d.ephemeris = make_meeus_ephemeris();
  auto force = std::make_shared<const SolidEarthTides>();
  d.add(force);  // the environment then carries the Sun, the Moon and the rotation
  const SolidEarthTides& tides = *force;
  const DynamicsEnvironment env = environment_at(d, 100.0);
  const Vec3d r(1200e3, -6500e3, 1800e3), v(7000, 1000, 1500);
  for (auto _ : state) benchmark::DoNotOptimize(tides.acceleration(d, env, r, v, 100.0));
}
BENCHMARK(BM_TideAcceleration);

void BM_TidesLongPeriodDrift(benchmark::State& state) {
  const double dc[3] = {-3e-9, 1e-9, 2e-9}, ds[3] = {0, -1e-9, 5e-10};
  const leo::MeanOrbit o{7178e3, 1e-3, 98.6 * constants::deg, 1.0, 0.5};
  for (auto _ : state) benchmark::DoNotOptimize(leo::tides_long_period_inclination_rate(o, dc, ds, 0.3));
}
BENCHMARK(BM_TidesLongPeriodDrift);

void BM_MoonSixTerms(benchmark::State& state) {
  const leo::MeanOrbit o{7178e3, 1e-3, 98.6 * constants::deg, 1.0, 0.5};
  const leo::MoonDirection m{384400e3, 0.4, 0.1, 1.3};
  for (auto _ : state) benchmark::DoNotOptimize(leo::moon_long_period_inclination_rate(o, m));
}
BENCHMARK(BM_MoonSixTerms);

void BM_KingHeleRatio(benchmark::State& state) {
  const leo::MeanOrbit o{7067e3, 1e-3, 98.2 * constants::deg, 1.0, 0.5};
  for (auto _ : state) benchmark::DoNotOptimize(leo::king_hele_inclination_to_sma_ratio(o));
}
BENCHMARK(BM_KingHeleRatio);

// A whole CMA-ES run on the 10-D sphere to 1e-10 (the optimiser's own overhead per evaluation).
void BM_CmaesSphere10(benchmark::State& state) {
  optim::CmaesSettings s;
  s.sigma0 = 0.5;
  s.stop_fitness = 1e-10;
  const auto sphere = [](const std::vector<double>& x) {
    double v = 0;
    for (double xi : x) v += xi * xi;
    return v;
  };
  int evals = 0;
  for (auto _ : state) evals = optim::cmaes_minimize(sphere, std::vector<double>(10, 1.0), s).evaluations;
  state.counters["evaluations"] = evals;
}
BENCHMARK(BM_CmaesSphere10)->Unit(benchmark::kMillisecond);

}  // namespace
