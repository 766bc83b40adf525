// CMA-ES, the (μ/μ_w, λ) evolution strategy with covariance matrix adaptation, after Hansen 2016,
// "The CMA Evolution Strategy: A Tutorial" (arXiv:1604.00772): sampling (eqs. 38–40), selection and
// recombination of the mean (41), cumulative step-size adaptation (43–44), the rank-one and rank-μ
// covariance update (45–47) with the stall of p_c (h_σ), and the default strategy parameters of its
// Table 1 with positive weights only (w_i = 0 for i > μ: the original rank-μ update, no active
// negative weights). Used offline to tune the LEO control margins (Cavallari 2019 §3.9: a Java
// CMA-ES by Hansen on a reduced domain).
// Box bounds: the candidate is repaired onto the box before it is evaluated and the squared distance
// of the repair, scaled by `bound_penalty`, is added to its value (Hansen 2016 §B.3, "repair" with a
// penalty), so that the distribution is pulled back inside.
// Deterministic: the normals are drawn from one sk::RandomStream keyed by the seed.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sk/core/types.hpp"

namespace sk::optim {

struct CmaesSettings {
  double sigma0 = 0.3;              // initial step size (in the units of x)
  int population = 0;               // λ; 0: 4 + ⌊3 ln n⌋ (Hansen 2016 Table 1)
  int max_evaluations = 0;          // 0: 1000 n² (as Hansen 2016 Appendix C's purecmaes)
  double stop_fitness = -1e300;     // stop when the best value falls below this
  double tol_x = 1e-12;             // stop when σ·max √C_ii falls below this
  double tol_fun = 1e-12;           // stop when the generation's value range and the last 10 best values span less
  std::uint64_t seed = 1;
  std::optional<std::vector<double>> lower, upper;  // box bounds (both or none)
  double bound_penalty = 1e3;       // per unit squared repair distance, in value units
};

struct CmaesResult {
  std::vector<double> x;        // best point found (inside the bounds)
  double f = 0.0;               // its value
  int evaluations = 0;
  int generations = 0;
  std::string stop_reason;      // "stop_fitness", "tol_x", "tol_fun", "max_evaluations"
  double sigma = 0.0;           // final step size
};

using Objective = std::function<double(const std::vector<double>&)>;

// Minimises f from x0. Throws InputError for an empty x0, a non-positive σ0, bounds of the wrong
// size or with lower ≥ upper, and NumericalError when f returns NaN.
CmaesResult cmaes_minimize(const Objective& f, const std::vector<double>& x0, const CmaesSettings& settings = {});

}  // namespace sk::optim
