// Fateman's product benchmark in DA form (issue #3): p = (1 + x_1 + ... + x_n)^m, q = (1 - x_1 - ...
// - x_n)^m, time p * q truncated at order 2m. "Product" times the multiplication only (the factors are
// built outside the timed loop, as in Fateman's original benchmark); "WithPowers" also times building
// both factors by repeated squaring. DACE reference (issue text, one core): n=6/o=10 0.20 ms,
// n=10/o=10 11.0 ms, n=12/o=8 4.1 ms, n=6/o=20 81 ms.
#include <benchmark/benchmark.h>

#include "sk/da/da.hpp"

namespace {

using sk::da::DA;

void make_factors(const sk::da::ContextPtr& ctx, int nvars, int order, DA& p, DA& q) {
  DA s(ctx, 0.0);
  for (int i = 0; i < nvars; ++i) s += DA::variable(ctx, i);
  p = pow(1.0 + s, order / 2);
  q = pow(1.0 - s, order / 2);
}

void Product(benchmark::State& state) {
  const int nvars = int(state.range(0)), order = int(state.range(1));
  const auto ctx = sk::da::make_context(order, nvars);
  DA p, q;
  make_factors(ctx, nvars, order, p, q);
  for (auto _ : state) {
    DA r = p * q;
    benchmark::DoNotOptimize(r.coefficients().data());
  }
  state.counters["monomials"] = double(p.context()->size());
}

void WithPowers(benchmark::State& state) {
  const int nvars = int(state.range(0)), order = int(state.range(1));
  const auto ctx = sk::da::make_context(order, nvars);  // tables built once, outside the loop
  for (auto _ : state) {
    DA p, q;
    make_factors(ctx, nvars, order, p, q);
    DA r = p * q;
    benchmark::DoNotOptimize(r.coefficients().data());
  }
}

void fateman_sizes(benchmark::internal::Benchmark* b) {
  b->Args({6, 10})->Args({10, 10})->Args({12, 8})->Args({6, 20})->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(Product)->Apply(fateman_sizes);
BENCHMARK(WithPowers)->Apply(fateman_sizes);
