// Fuel-optimal PTPM (Dani 2022 §3.2–§3.3) on LEO event 1: the threshold bisection on a profile
// with a closed-form answer, then the smoothed and refined bang-bang solutions against the
// statements of the digest's §8 items 15–19.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "leo_event1.hpp"
#include "sk/cam/fuel_optimal.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::cam {
namespace {

const CamProblem& problem() {
  static const CamProblem p = make_problem(test::leo_event1(), 1e-6);
  return p;
}

TEST(CamFopBisection, ThresholdOfASinePrimerMatchesTheClosedForm) {
  // s(t) = sin t on [0, π]: the time with s > c is π − 2 asin c; for a burn of 1 the threshold is
  // c = sin((π − 1)/2) = cos ½.
  std::vector<double> t, s;
  const int n = 20001;
  for (int i = 0; i < n; ++i) {
    t.push_back(std::numbers::pi * i / (n - 1));
    s.push_back(std::sin(t.back()));
  }
  const ThresholdBisection b = bisect_switching_threshold(t, s, 1.0, 1e-9);
  ASSERT_TRUE(b.converged);
  EXPECT_NEAR(b.burn_time, 1.0, 1e-9);
  // The linear interpolant between samples π/20000 apart moves the crossing by ~h²/8·|s''|/|s'|
  // ≈ 3e-9 in time, hence in the threshold by |s'| times that.
  EXPECT_NEAR(b.threshold, std::cos(0.5), 1e-8);
  EXPECT_NEAR(time_above_threshold(t, s, std::cos(0.5)), 1.0, 1e-8);
  // A burn longer than the span has no threshold.
  EXPECT_THROW(bisect_switching_threshold(t, s, 4.0, 1e-9), NumericalError);
}

TEST(CamFop, LeoMinimumPoint) {
  const EnergyOptimalSolution eop = solve_ptpm(problem(), std::atof(std::getenv("SK_FOP_D1") ? std::getenv("SK_FOP_D1") : "3") * constants::two_pi, std::atof(std::getenv("SK_FOP_D2") ? std::getenv("SK_FOP_D2") : "1") * constants::two_pi);
  ASSERT_TRUE(eop.constraint_met);
  FuelOptimalOptions fo;
  if (const char* a = std::getenv("SK_FOP_AMAX")) fo.a_max_mps2 = std::atof(a);
  if (const char* a = std::getenv("SK_FOP_RHO0")) fo.rho_start = std::atof(a);
  if (const char* a = std::getenv("SK_FOP_TOL")) fo.bvp_rel_tolerance = std::atof(a);
  if (const char* a = std::getenv("SK_FOP_ATOL")) fo.bvp_abs_tolerance = std::atof(a);
  const FuelOptimalSolution f = solve_fuel_optimal_ptpm(problem(), eop, fo);
  std::printf("EOP dv %.6f m/s (burn %.1f s), threshold it %d burn %.1f s\n", eop.dv_mps, f.eop_burn_time_s,
              f.bisection.iterations, f.bisection.burn_time * f.time_unit_s);
  std::printf("smoothed: %s rho %.2e steps %d failed %d intervals %d newton %d dv %.6f burn %.1f SMD %.4f cpu %.2f s\n",
              f.smoothed_message.c_str(), f.rho, f.continuation_steps, f.failed_continuation_steps, f.mesh_intervals,
              f.newton_iterations, f.dv_smoothed_mps, f.burn_time_smoothed_s, f.smd_tca_smoothed, f.cpu_smoothed_s);
  std::printf("smoothing error %.3f m %.6f m/s; refined status %d dv %.6f burn %.1f SMD %.5f reentry %.3g m, %zu switches, cpu %.2f s\n",
              f.smoothing_error_m, f.smoothing_error_mps, f.refine_status, f.dv_mps, f.burn_time_s, f.smd_tca,
              f.reentry_position_error_m, f.switch_times_s.size(), f.cpu_refine_s);
  EXPECT_TRUE(f.smoothed_converged);
  EXPECT_TRUE(f.refined_converged);
}

}  // namespace
}  // namespace sk::cam
