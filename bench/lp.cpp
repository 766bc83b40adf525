// Speed of the LP layer (sk/optim/linear_program) on seeded random sparse programs shaped like a
// convex station-keeping cycle: bounded thrust fractions with a positive (fuel) cost, two-sided
// window rows, ~25 nonzeros per row. Cold solve versus warm start from the previous cycle's basis
// after a right-hand-side change (the MPC case). Figures go to docs/notes/optim.md.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "sk/optim/linear_program.hpp"

namespace {

using sk::optim::infinity;
using sk::optim::LinearProgram;
using sk::optim::LpSolution;
using sk::optim::LpSolver;
using sk::optim::LpSolverOptions;
using sk::optim::LpStatus;

struct ProgramFamily {
  LinearProgram base;
  std::vector<LinearProgram> perturbed;  // same matrix and costs, windows moved
};

// Variables 0 ≤ x ≤ 1 with cost in [0.5, 1.5]; rows l ≤ a x ≤ u with a window of half-width w
// around a x₀ for a random x₀ that fires ~10 % of the intervals, so the LP has to thrust to stay in
// every window it leaves at x = 0 (feasible by construction: x₀ satisfies all rows).
ProgramFamily make_family(int variables, int rows, int per_row, int n_perturbed, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), signed_unit(-1.0, 1.0);
  std::uniform_int_distribution<int> column(0, variables - 1);
  std::vector<double> x0(static_cast<std::size_t>(variables));
  for (double& x : x0) x = unit(rng) < 0.1 ? unit(rng) : 0.0;

  ProgramFamily f;
  f.base.reserve(variables, rows, static_cast<long>(rows) * per_row);
  for (int j = 0; j < variables; ++j) f.base.add_variable(0.0, 1.0, 0.5 + unit(rng));
  std::vector<double> centre(static_cast<std::size_t>(rows)), half_width(static_cast<std::size_t>(rows));
  for (int i = 0; i < rows; ++i) {
    double activity = 0.0;
    const int row = f.base.add_row(0.0, 0.0);
    for (int k = 0; k < per_row; ++k) {
      const int j = column(rng);
      const double a = signed_unit(rng);
      f.base.add_coefficient(row, j, a);
      activity += a * x0[static_cast<std::size_t>(j)];
    }
    const auto si = static_cast<std::size_t>(i);
    half_width[si] = 0.05 + 0.2 * unit(rng);
    centre[si] = activity + 0.8 * half_width[si] * signed_unit(rng);
    f.base.set_row_bounds(i, centre[si] - half_width[si], centre[si] + half_width[si]);
  }
  for (int p = 0; p < n_perturbed; ++p) {
    LinearProgram lp = f.base;
    for (int i = 0; i < rows; ++i) {
      const auto si = static_cast<std::size_t>(i);
      // Shift each window by up to 10 % of its half-width; x₀ stays feasible (|offset| ≤ 0.9 w).
      const double shift = 0.1 * half_width[si] * signed_unit(rng);
      lp.set_row_bounds(i, centre[si] + shift - half_width[si], centre[si] + shift + half_width[si]);
    }
    f.perturbed.push_back(std::move(lp));
  }
  return f;
}

const ProgramFamily& family(int variables, int rows, int per_row) {
  // One family per size, built once outside the timed loops.
  static std::vector<std::pair<std::vector<int>, ProgramFamily>> cache;
  for (auto& [key, value] : cache)
    if (key == std::vector<int>{variables, rows, per_row}) return value;
  cache.emplace_back(std::vector<int>{variables, rows, per_row},
                     make_family(variables, rows, per_row, 8, 20261212));
  return cache.back().second;
}

void set_counters(benchmark::State& state, const LinearProgram& lp, double iterations, double solves) {
  state.counters["variables"] = lp.variables();
  state.counters["rows"] = lp.rows();
  state.counters["nonzeros"] = static_cast<double>(lp.nonzeros());
  state.counters["simplex_iterations"] = iterations / solves;
}

// Validation, packing into CLP's column matrix and loading, without a simplex iteration.
void BM_LpLoadOnly(benchmark::State& state) {
  const ProgramFamily& f = family(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                  static_cast<int>(state.range(2)));
  LpSolverOptions options;
  options.max_iterations = 0;
  options.warm_start = false;
  LpSolver solver(options);
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(f.base));
  set_counters(state, f.base, 0.0, 1.0);
}

// Fourth argument: 0 dual simplex (the default), 1 primal simplex, 2 barrier with crossover.
void BM_LpColdSolve(benchmark::State& state) {
  const ProgramFamily& f = family(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                  static_cast<int>(state.range(2)));
  LpSolverOptions options;
  options.method = state.range(3) == 1   ? LpSolverOptions::Method::primal_simplex
                   : state.range(3) == 2 ? LpSolverOptions::Method::barrier
                                         : LpSolverOptions::Method::dual_simplex;
  double iterations = 0.0, solves = 0.0;
  std::size_t p = 0;
  for (auto _ : state) {
    LpSolver solver(options);
    const LpSolution s = solver.solve(f.perturbed[p]);
    if (s.status != LpStatus::optimal) state.SkipWithError("cold solve not optimal");
    iterations += s.iterations;
    solves += 1.0;
    p = (p + 1) % f.perturbed.size();
  }
  set_counters(state, f.base, iterations, solves);
}

// Each solve starts from the optimal basis of the previous (differently perturbed) program.
void BM_LpWarmSolve(benchmark::State& state) {
  const ProgramFamily& f = family(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                  static_cast<int>(state.range(2)));
  LpSolver solver;
  if (solver.solve(f.base).status != LpStatus::optimal) state.SkipWithError("base not optimal");
  double iterations = 0.0, solves = 0.0;
  std::size_t p = 0;
  for (auto _ : state) {
    const LpSolution s = solver.solve(f.perturbed[p]);
    if (s.status != LpStatus::optimal || !s.warm_started) state.SkipWithError("warm solve failed");
    iterations += s.iterations;
    solves += 1.0;
    p = (p + 1) % f.perturbed.size();
  }
  set_counters(state, f.base, iterations, solves);
}

// (variables, rows, nonzeros per row): the brief's 7-day cycle at 1,080 s (4N = 2,240 thrust
// variables, ~2,000 window rows, ~50k nonzeros), and a three-times larger program (a random
// 22,400 × 20,000 program needed more than 7 CPU minutes cold: its LU fill is far denser than a
// planner's block structure).
#define SK_LP_SIZES ->Args({2240, 2000, 25})->Args({6720, 6000, 25})->Unit(benchmark::kMillisecond)
BENCHMARK(BM_LpLoadOnly) SK_LP_SIZES;
BENCHMARK(BM_LpColdSolve)
    ->Args({2240, 2000, 25, 0})
    ->Args({2240, 2000, 25, 1})
    ->Args({2240, 2000, 25, 2})
    ->Args({6720, 6000, 25, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LpWarmSolve) SK_LP_SIZES;

}  // namespace
