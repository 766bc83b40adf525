// Fuel-optimal low-thrust collision avoidance (Dani 2022 §3.3, issue #15 item 5) on LEO event 1 of
// data.dat at a_max = 1.5e-5 m/s²: one FOP solve (threshold bisection, smoothed collocation with ρ
// continuation to 1e-4, discontinuous refinement) at the grid's minimum-Δv point (3 revolutions
// before TCA, 1 after), and the whole default LEO grid — EOP at all 48 points, FOP at the minimum
// (issue target < 5 s).
#include <benchmark/benchmark.h>

#include "../tests/unit/cam/leo_event1.hpp"
#include "sk/cam/fuel_optimal.hpp"
#include "sk/cam/grid.hpp"
#include "sk/core/constants.hpp"

namespace {

const sk::cam::CamProblem& problem() {
  static const sk::cam::CamProblem p = sk::cam::make_problem(sk::cam::test::leo_event1(), 1e-6);
  return p;
}

void BM_FopOneSolve(benchmark::State& state) {
  const sk::cam::EnergyOptimalSolution eop =
      sk::cam::solve_ptpm(problem(), 3.0 * sk::constants::two_pi, 1.0 * sk::constants::two_pi);
  sk::cam::FuelOptimalOptions o;
  o.refine_discontinuous = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(sk::cam::solve_fuel_optimal_ptpm(problem(), eop, o));
}
BENCHMARK(BM_FopOneSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LeoGridEopPlusFopAtMinimum(benchmark::State& state) {
  for (auto _ : state) {
    const sk::cam::GridResult g = sk::cam::run_grid(problem(), sk::cam::GridOptions{});
    benchmark::DoNotOptimize(sk::cam::solve_fuel_optimal_ptpm(problem(), g.points[g.best]));
  }
}
BENCHMARK(BM_LeoGridEopPlusFopAtMinimum)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
