// Collocation solver for multipoint boundary-value problems with unknown parameters, written for the
// smoothed fuel-optimal avoidance manoeuvre of Dani 2022 §3.3 (who used MATLAB's bvp5c): the
// 3-stage Lobatto IIIA formula (Simpson's rule with the C¹ cubic Hermite interpolant, 4th order) of
// Kierzenka & Shampine 2001 (the method of MATLAB's bvp4c), Newton on the collocation equations with
// Eigen's sparse LU and a backtracking line search, and mesh refinement by residual control of the
// interpolant (Kierzenka & Shampine 2001 §3: the residual r(t) = S'(t) − f(t, S(t)) vanishes at the
// nodes and midpoints, so it is sampled at the two interior points of 5-point Lobatto quadrature).
// A problem is split into regions [τ_k, τ_{k+1}] with their own meshes; the conditions couple the
// values at every region's ends (interior-point conditions, jumps) and the parameters.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

namespace sk::cam {

using VecXd = Eigen::VectorXd;
using MatXd = Eigen::MatrixXd;

struct BvpProblem {
  int dimension = 0;   // n, the ODE's state size (the same in every region)
  int parameters = 0;  // m, unknown constants
  std::vector<double> breakpoints;  // τ₀ < τ₁ < … < τ_K: region k is [τ_k, τ_{k+1}]
  // y' = f(region, t, y, p).
  std::function<VecXd(int, double, const VecXd&, const VecXd&)> rhs;
  // ∂f/∂y (n×n) and ∂f/∂p (n×m) into dfdy, dfdp (already sized); when empty, forward differences.
  std::function<void(int, double, const VecXd&, const VecXd&, MatXd&, MatXd&)> jacobian;
  // n·K + m conditions on the values at each region's left (ya[k]) and right (yb[k]) ends and on p
  // (their Jacobian by central differences, exact for conditions at most quadratic in each variable).
  std::function<VecXd(const std::vector<VecXd>&, const std::vector<VecXd>&, const VecXd&)> conditions;
};

struct BvpRegionMesh {
  std::vector<double> t;  // increasing, t.front() = τ_k, t.back() = τ_{k+1}
  std::vector<VecXd> y;
};

struct BvpSolution {
  std::vector<BvpRegionMesh> regions;
  VecXd parameters;
  bool converged = false;
  double max_residual = 0.0;  // largest scaled interval residual (≤ 1 when converged)
  int newton_iterations = 0;  // over all meshes
  int meshes = 0;             // meshes solved (1 + refinements)
  std::string message;
  int intervals() const;
};

struct BvpOptions {
  // Residual control, component j: |r_j| ≤ abs_tolerance_j + rel_tolerance·|f_j| at the two
  // interior Lobatto points of every interval (bvp4c's RelTol/AbsTol, in the max norm).
  double rel_tolerance = 1e-6;
  VecXd abs_tolerance;  // size n; empty = rel_tolerance·1e-3 for every component
  int max_intervals = 20000;
  int max_newton_iterations = 40;
  int max_meshes = 25;
  double newton_tolerance = 1e-11;  // on the max-norm Newton step, relative to 1 + |z|
  // Or on the max-norm of the collocation and condition equations (absolute: scale the problem so
  // that its unknowns are of order one).
  double residual_tolerance = 1e-10;
  bool refine = true;               // false: solve on the given mesh only (convergence-order tests)
  // Passes of residual-driven refinement of the guess before the first Newton solve (for a guess
  // that is a nearby problem's solution, as in continuation; 0 for a rough guess).
  int refine_guess_passes = 0;
};

// guess: a mesh per region (at least two nodes each) with values there, and the parameters.
BvpSolution solve_bvp(const BvpProblem& problem, const BvpSolution& guess, const BvpOptions& options = {});

// The C¹ cubic interpolant of a solution at t in region k (clamped to the region).
VecXd bvp_evaluate(const BvpProblem& problem, const BvpSolution& s, int region, double t);

}  // namespace sk::cam
