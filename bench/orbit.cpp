// Speed of the orbit-state conversions (sk/orbit). Figures go to docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/orbit/equinoctial.hpp"
#include "sk/orbit/kepler.hpp"
#include "sk/orbit/keplerian.hpp"
#include "sk/orbit/local_frames.hpp"
#include "sk/orbit/synchronous.hpp"

namespace {

using namespace sk::orbit;

// Kepler's equation over 1024 mean anomalies spread over (−π, π], at one eccentricity.
void BM_KeplerEquation(benchmark::State& state) {
  const double e = static_cast<double>(state.range(0)) / 1e6;
  std::vector<double> M(1024);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(-sk::constants::pi, sk::constants::pi);
  for (double& m : M) m = U(rng);
  for (auto _ : state) {
    for (double m : M) benchmark::DoNotOptimize(eccentric_from_mean(m, e));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(M.size()));
}
BENCHMARK(BM_KeplerEquation)->Arg(1000)->Arg(100000)->Arg(700000)->Arg(990000)->Arg(999999);

const Keplerian orbit{2.4e7, 0.35, 0.8, 1.1, -0.4, 2.0};

void BM_KeplerianToCartesian(benchmark::State& state) {
  Keplerian k = orbit;
  for (auto _ : state) {
    k.true_anomaly += 1e-3;
    benchmark::DoNotOptimize(keplerian_to_cartesian(k));
  }
}
BENCHMARK(BM_KeplerianToCartesian);

void BM_CartesianToKeplerian(benchmark::State& state) {
  CartesianState<double> s = keplerian_to_cartesian(orbit);
  for (auto _ : state) {
    s.r(0) += 1e-3;
    benchmark::DoNotOptimize(cartesian_to_keplerian(s));
  }
}
BENCHMARK(BM_CartesianToKeplerian);

void BM_CartesianToEquinoctial(benchmark::State& state) {
  CartesianState<double> s = keplerian_to_cartesian(orbit);
  for (auto _ : state) {
    s.r(0) += 1e-3;
    benchmark::DoNotOptimize(cartesian_to_equinoctial(s));
  }
}
BENCHMARK(BM_CartesianToEquinoctial);

void BM_EquinoctialToCartesian(benchmark::State& state) {
  Equinoctial eq = keplerian_to_equinoctial(orbit);
  for (auto _ : state) {
    eq.mean_longitude += 1e-3;
    benchmark::DoNotOptimize(equinoctial_to_cartesian(eq));
  }
}
BENCHMARK(BM_EquinoctialToCartesian);

void BM_SynchronousRoundTrip(benchmark::State& state) {
  SynchronousElements x{1e-9, 2e-4, -1e-4, 1e-3, 5e-4, 0.01};
  for (auto _ : state) {
    x.dL += 1e-6;
    benchmark::DoNotOptimize(
        cartesian_to_synchronous(synchronous_to_cartesian(x, 0.3, 1.0), 0.3, 1.0));
  }
}
BENCHMARK(BM_SynchronousRoundTrip);

void BM_RtnCovarianceToInertial(benchmark::State& state) {
  const CartesianState<double> s = keplerian_to_cartesian(orbit);
  sk::Mat6d C = sk::Mat6d::Identity();
  for (auto _ : state) {
    C(0, 0) += 1e-9;
    benchmark::DoNotOptimize(rtn_covariance_to_inertial(C, s.r, s.v, LocalVelocity::rotating));
  }
}
BENCHMARK(BM_RtnCovarianceToInertial);

}  // namespace
