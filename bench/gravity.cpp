// Time per spherical-harmonic gravity evaluation (SphericalHarmonicGravity): acceleration only and
// acceleration + gradient, at degree/order 10 (embedded EGM96) and 70 (JGM-3), at a GEO and a LEO
// position. Also the DA acceleration (order 2, 6 variables, degree 10) that the DA planners use.
#include "sk/env/gravity.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "sk/da/da.hpp"

namespace {

const sk::GravityModel& jgm3() {
  static const sk::GravityModel model =
      sk::read_gravity_model(std::string(SK_SHARED_DATA_DIR) + "/gravity/JGM3.cof.gz");
  return model;
}

sk::SphericalHarmonicGravity field(int degree) {
  return degree <= 10 ? sk::SphericalHarmonicGravity(sk::default_gravity_model(), degree, degree)
                      : sk::SphericalHarmonicGravity(jgm3(), degree, degree);
}

sk::Vec3d position(bool geo) {
  return geo ? sk::Vec3d(42164.12e3 * std::cos(1.047), 42164.12e3 * std::sin(1.047), 1.2e4)
             : sk::Vec3d(4.1e6, -3.3e6, 4.2e6);
}

// Arguments: degree, 1 = GEO / 0 = LEO. The position is nudged each call so that nothing is
// hoisted.
void acceleration(benchmark::State& state) {
  const sk::SphericalHarmonicGravity g = field(static_cast<int>(state.range(0)));
  sk::Vec3d r = position(state.range(1) == 1);
  for (auto _ : state) {
    r(2) += 1e-3;
    benchmark::DoNotOptimize(g.acceleration(r));
  }
}
BENCHMARK(acceleration)->Args({10, 1})->Args({10, 0})->Args({70, 0})->Args({70, 1});

void acceleration_and_gradient(benchmark::State& state) {
  const sk::SphericalHarmonicGravity g = field(static_cast<int>(state.range(0)));
  sk::Vec3d r = position(state.range(1) == 1);
  sk::Mat3d gradient;
  for (auto _ : state) {
    r(2) += 1e-3;
    benchmark::DoNotOptimize(g.acceleration(r, &gradient));
    benchmark::DoNotOptimize(gradient);
  }
}
BENCHMARK(acceleration_and_gradient)->Args({10, 1})->Args({10, 0})->Args({70, 0});

void acceleration_da(benchmark::State& state) {
  const sk::SphericalHarmonicGravity g = field(10);
  const auto context = sk::da::make_context(static_cast<int>(state.range(0)), 6);
  const sk::Vec3d r0 = position(true);
  sk::Vec3<sk::da::DA> r;
  for (int i = 0; i < 3; ++i) r(i) = sk::da::DA::variable(context, i, r0(i));
  for (auto _ : state) benchmark::DoNotOptimize(g.acceleration(r));
}
BENCHMARK(acceleration_da)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace
