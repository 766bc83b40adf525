// Cost of one Sun + Moon evaluation for each ephemeris model, of the third-body acceleration, the
// conical shadow function and the Harris–Priester density. Results go to docs/PERFORMANCE.md.
#include "sk/env/ephemeris.hpp"

#include <benchmark/benchmark.h>

#include <string>

#include "sk/env/atmosphere.hpp"
#include "sk/env/jpl_ephemeris.hpp"
#include "sk/env/shadow.hpp"

namespace {

const sk::Epoch t0 = sk::Epoch::from_calendar(2003, 3, 1, 0, 0, 0.0, sk::TimeScale::TDB);

// Steps of 97 s so that successive calls do not hit identical arguments.
template <class Model>
void sun_and_moon(benchmark::State& state, const Model& model) {
  double dt = 0.0;
  for (auto _ : state) {
    const sk::Epoch t = t0 + dt;
    benchmark::DoNotOptimize(model.sun(t));
    benchmark::DoNotOptimize(model.moon(t));
    dt += 97.0;
    if (dt > 300 * 86400.0) dt = 0.0;
  }
}

void BM_SunMoon_LowPrecision(benchmark::State& state) {
  sun_and_moon(state, *sk::make_low_precision_ephemeris());
}
void BM_SunMoon_Meeus(benchmark::State& state) { sun_and_moon(state, *sk::make_meeus_ephemeris()); }
void BM_SunMoon_JplDe405(benchmark::State& state) {
  sun_and_moon(state, *sk::make_jpl_ephemeris(std::string(SK_SHARED_DATA_DIR) +
                                              "/ephemerides/unxp0003.405"));
}
// The Chebyshev evaluation alone, at a TDB Julian date (no Epoch → TDB conversion).
void BM_SunMoon_JplDe405AtTdbJd(benchmark::State& state) {
  const sk::JplEphemeris de =
      sk::JplEphemeris::read(std::string(SK_SHARED_DATA_DIR) + "/ephemerides/unxp0003.405");
  double fraction = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(de.state(sk::Body::Sun, sk::Body::Earth, 2452700.5, fraction));
    benchmark::DoNotOptimize(de.state(sk::Body::Moon, sk::Body::Earth, 2452700.5, fraction));
    fraction += 1.1e-3;
    if (fraction > 300.0) fraction = 0.0;
  }
}
// The series alone at a given T (no Epoch → TT conversion).
void BM_SunMoon_LowPrecisionSeriesOnly(benchmark::State& state) {
  double tc = 0.03;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sk::sun_position_low_precision_series(tc));
    benchmark::DoNotOptimize(sk::moon_position_low_precision_series(tc));
    tc += 1e-7;
  }
}
// Epoch → TDB Julian date alone, the overhead every model pays.
void BM_EpochToTdb(benchmark::State& state) {
  double dt = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize((t0 + dt).jd(sk::TimeScale::TDB));
    dt += 97.0;
  }
}

void BM_ThirdBodyAcceleration(benchmark::State& state) {
  const sk::Vec3d moon(3.1e8, 2.2e8, 0.9e8);
  sk::Vec3d r(42164e3, 1e3, 2e3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sk::third_body_acceleration(r, moon, 4.9028e12));
    r.x() += 1.0;
  }
}

void BM_ShadowConical(benchmark::State& state) {
  const sk::Vec3d sun(1.496e11, 0, 0);
  sk::Vec3d r(-42164e3 * 0.99, 6.3e6, 0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sk::shadow_fraction_conical(r, sun));
    r.y() += 1e-3;
  }
}

void BM_HarrisPriester(benchmark::State& state) {
  const sk::Vec3d sun(1.496e11, 0, 0);
  sk::Vec3d r(6778e3, 0, 1e3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sk::harris_priester_density(r, sun, 6.0));
    r.z() += 1.0;
  }
}

}  // namespace

BENCHMARK(BM_SunMoon_LowPrecision);
BENCHMARK(BM_SunMoon_LowPrecisionSeriesOnly);
BENCHMARK(BM_SunMoon_Meeus);
BENCHMARK(BM_SunMoon_JplDe405);
BENCHMARK(BM_SunMoon_JplDe405AtTdbJd);
BENCHMARK(BM_EpochToTdb);
BENCHMARK(BM_ThirdBodyAcceleration);
BENCHMARK(BM_ShadowConical);
BENCHMARK(BM_HarrisPriester);
