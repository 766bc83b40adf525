// Time per atmospheric density call for drag: NRLMSISE-00 (Picone et al. 2002) alone at 400 km
// (daily Ap and the 3-hour ap history) and at 60 km (the middle-atmosphere branch), the whole
// truth-model call from an epoch and an Earth-fixed position (geodetic conversion, space-weather
// lookup, the model with anomalous oxygen), and the Harris–Priester and exponential models for
// comparison. Recorded in docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "sk/env/atmosphere.hpp"
#include "sk/env/nrlmsise00.hpp"

namespace {

sk::Nrlmsise00Input reference_input(double altitude_km) {
  sk::Nrlmsise00Input in;
  in.day_of_year = 172;
  in.seconds_of_day = 29000.0;
  in.altitude_km = altitude_km;
  in.latitude_deg = 60.0;
  in.longitude_deg = -70.0;
  in.local_solar_time_h = 16.0;
  in.ap_history.fill(100.0);
  return in;
}

void BM_Nrlmsise00(benchmark::State& state) {
  sk::Nrlmsise00Input in = reference_input(static_cast<double>(state.range(0)));
  const sk::Nrlmsise00Switches sw =
      state.range(1) ? sk::Nrlmsise00Switches::ap_history() : sk::Nrlmsise00Switches::standard();
  for (auto _ : state) {
    in.latitude_deg += 1e-9;  // defeat hoisting
    benchmark::DoNotOptimize(sk::nrlmsise00(in, sw).mass_density_with_anomalous_o);
  }
}
BENCHMARK(BM_Nrlmsise00)->Args({400, 0})->Args({400, 1})->Args({60, 0});

void BM_Nrlmsise00Atmosphere(benchmark::State& state) {
  static const auto weather = std::make_shared<const sk::SpaceWeatherTable>(sk::SpaceWeatherTable::read(
      std::string(SK_SHARED_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2_snapshot_20200224.txt"));
  const sk::Nrlmsise00Atmosphere atmosphere(weather);
  sk::Epoch t = sk::Epoch::from_calendar(2019, 6, 1, 12);
  const sk::Vec3d r(4.1e6, -3.3e6, 4.2e6);
  for (auto _ : state) {
    t += 1.0;
    benchmark::DoNotOptimize(atmosphere.density(t, r));
  }
}
BENCHMARK(BM_Nrlmsise00Atmosphere);

void BM_HarrisPriester(benchmark::State& state) {
  sk::Vec3d r(4.1e6, -3.3e6, 4.2e6);
  const sk::Vec3d sun(1.0e11, 1.0e11, 0.4e11);
  for (auto _ : state) {
    r.x() += 1e-6;
    benchmark::DoNotOptimize(sk::harris_priester_density(r, sun));
  }
}
BENCHMARK(BM_HarrisPriester);

void BM_Exponential(benchmark::State& state) {
  sk::Vec3d r(4.1e6, -3.3e6, 4.2e6);
  for (auto _ : state) {
    r.x() += 1e-6;
    benchmark::DoNotOptimize(sk::exponential_density_at(r));
  }
}
BENCHMARK(BM_Exponential);

}  // namespace
