// The interior-point option of LpSolver (LpSolverOptions::Method::barrier_no_crossover, CLP's
// ClpSolve::useBarrierNoCross) against the simplex on LPs whose optimal face is an edge. Analytic
// truth: a simplex method ends on a vertex (a basic solution); a primal–dual interior-point method
// follows the central path, whose limit is the analytic centre of the optimal face (Güler & Ye 1993,
// "Convergence behavior of interior-point algorithms", Math. Programming 60), a point in the
// face's relative interior. Both have the same optimal objective.
//
// Edge 1: min x + y s.t. x + y ≥ 1, 0 ≤ x ≤ 1, 0 ≤ y ≤ 1. Optimal face: x + y = 1, x ∈ [0, 1];
// analytic centre: max ln x + ln(1 − x) + ln y + ln(1 − y) on the face → x = y = 1/2.
// Edge 2: the same with 0 ≤ y ≤ 3. On the face y = 1 − x ∈ [0, 1] and the centre maximises
// ln x + 2 ln(1 − x) + ln(2 + x): 1/x − 2/(1 − x) + 1/(2 + x) = 0, i.e. x² + x − 1/2 = 0,
// x = (√3 − 1)/2 = 0.36603.
//
// Tolerances: the objective to 1e-7 (CLP's barrier stops at a relative duality gap of about 1e-8
// on O(1) data). The centre to 1e-3: Mehrotra's predictor–corrector takes long steps, so it ends
// near, not on, the central path; 1e-3 of an edge of length √2 is far from either vertex (distance
// ≥ 0.36), which is the property the convex planner's use of the option rests on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sk/optim/linear_program.hpp"

namespace sk::optim {
namespace {

LinearProgram edge(double y_upper) {
  LinearProgram lp;
  const int x = lp.add_variable(0.0, 1.0, 1.0, "x");
  const int y = lp.add_variable(0.0, y_upper, 1.0, "y");
  const int row = lp.add_row(1.0, infinity, "x + y >= 1");
  lp.add_coefficient(row, x, 1.0);
  lp.add_coefficient(row, y, 1.0);
  return lp;
}

LpSolution solve_with(LpSolverOptions::Method method, const LinearProgram& lp) {
  LpSolverOptions options;
  options.method = method;
  LpSolver solver(options);
  return solver.solve(lp);
}

bool on_a_vertex(const LpSolution& s) {
  // The edge's vertices are (1, 0) and (0, 1).
  return (std::abs(s.x[0] - 1.0) < 1e-9 && std::abs(s.x[1]) < 1e-9) ||
         (std::abs(s.x[0]) < 1e-9 && std::abs(s.x[1] - 1.0) < 1e-9);
}

TEST(InteriorPoint, SimplexReturnsAVertexOfTheOptimalEdge) {
  for (const auto method : {LpSolverOptions::Method::dual_simplex, LpSolverOptions::Method::primal_simplex}) {
    const LpSolution s = solve_with(method, edge(1.0));
    ASSERT_EQ(s.status, LpStatus::optimal);
    EXPECT_NEAR(s.objective, 1.0, 1e-9);
    EXPECT_TRUE(on_a_vertex(s)) << "method " << static_cast<int>(method) << " x " << s.x[0] << " y " << s.x[1];
  }
}

// CLP 1.17's crossover (Method::barrier) does not move a superbasic variable whose reduced cost is
// zero to a bound: on this edge it keeps the barrier's centre. Only the face is asserted (the
// point is printed): "barrier" is not a vertex method.
TEST(InteriorPoint, BarrierWithCrossoverEndsOnTheOptimalFace) {
  const LpSolution s = solve_with(LpSolverOptions::Method::barrier, edge(1.0));
  ASSERT_EQ(s.status, LpStatus::optimal);
  std::printf("edge 1, barrier with crossover: x %.9f y %.9f\n", s.x[0], s.x[1]);
  EXPECT_NEAR(s.objective, 1.0, 1e-9);
  EXPECT_NEAR(s.x[0] + s.x[1], 1.0, 1e-9);
}

TEST(InteriorPoint, BarrierWithoutCrossoverReturnsTheCentreOfTheEdge) {
  const LpSolution s = solve_with(LpSolverOptions::Method::barrier_no_crossover, edge(1.0));
  ASSERT_EQ(s.status, LpStatus::optimal);
  std::printf("edge 1: x %.6f y %.6f objective %.9f, %d iterations\n", s.x[0], s.x[1], s.objective, s.iterations);
  EXPECT_NEAR(s.objective, 1.0, 1e-7);
  EXPECT_NEAR(s.x[0], 0.5, 1e-3);
  EXPECT_NEAR(s.x[1], 0.5, 1e-3);
  EXPECT_FALSE(on_a_vertex(s));
}

TEST(InteriorPoint, AsymmetricEdgeCentreIsTheAnalyticCentre) {
  const LpSolution s = solve_with(LpSolverOptions::Method::barrier_no_crossover, edge(3.0));
  ASSERT_EQ(s.status, LpStatus::optimal);
  const double centre = 0.5 * (std::sqrt(3.0) - 1.0);
  std::printf("edge 2: x %.6f y %.6f (analytic centre x %.6f) objective %.9f\n", s.x[0], s.x[1], centre,
              s.objective);
  EXPECT_NEAR(s.objective, 1.0, 1e-7);
  EXPECT_NEAR(s.x[0], centre, 1e-3);
  EXPECT_NEAR(s.x[1], 1.0 - centre, 1e-3);
}

TEST(InteriorPoint, IsNeverWarmStarted) {
  LpSolverOptions options;
  options.method = LpSolverOptions::Method::barrier_no_crossover;
  LpSolver solver(options);
  const LinearProgram lp = edge(1.0);
  const LpSolution first = solver.solve(lp);
  const LpSolution second = solver.solve(lp);
  ASSERT_EQ(second.status, LpStatus::optimal);
  EXPECT_FALSE(first.warm_started);
  EXPECT_FALSE(second.warm_started);  // an interior point has no basis to restart from
  EXPECT_NEAR(second.x[0], 0.5, 1e-3);
}

TEST(InteriorPoint, UniqueOptimumIsTheSameVertexAsTheSimplex) {
  // min x + 2y on the same set: the optimal face is the vertex (1, 0).
  LinearProgram lp = edge(1.0);
  lp.set_cost(1, 2.0);
  const LpSolution s = solve_with(LpSolverOptions::Method::barrier_no_crossover, lp);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_NEAR(s.objective, 1.0, 1e-7);
  EXPECT_NEAR(s.x[0], 1.0, 1e-6);
  EXPECT_NEAR(s.x[1], 0.0, 1e-6);
}

}  // namespace
}  // namespace sk::optim
