// Accuracy of the benchmark configuration (bench/propagation.cpp): one year of GEO with EGM96 10×10,
// Sun, Moon (DE405), SRP with eclipses, propagated at the benchmark's tolerance and compared with a
// tight-tolerance reference run of the same model. The requirement is 1 m after one year.
#include <gtest/gtest.h>

#include "propagation_geo_benchmark_config.hpp"

namespace {

using namespace sk;

TEST(PropagationAccuracy, BenchmarkToleranceIsWithinOneMetreOfATightReferenceAfterAYear) {
  const bench_config::GeoYear g = bench_config::make_geo_year(SK_SHARED_DATA_DIR);
  const auto fast = propagate::propagate(g.dynamics, bench_config::benchmark_integrator(), g.request);
  propagate::IntegratorSettings tight;
  tight.adaptive.abs_tol = 1e-8;
  tight.adaptive.rel_tol = 0.0;
  tight.adaptive.initial_step = 60.0;
  const auto ref = propagate::propagate(g.dynamics, tight, g.request);
  const double err = (fast.final_state.state.head<3>() - ref.final_state.state.head<3>()).norm();
  // A second reference one decade tighter tells how good the reference itself is.
  tight.adaptive.abs_tol = 1e-9;
  const auto ref2 = propagate::propagate(g.dynamics, tight, g.request);
  const double ref_err = (ref2.final_state.state.head<3>() - ref.final_state.state.head<3>()).norm();
  RecordProperty("benchmark_error_m", std::to_string(err));
  RecordProperty("benchmark_steps", std::to_string(fast.steps));
  RecordProperty("reference_error_m", std::to_string(ref_err));
  std::printf("benchmark config: %.4f m after one year (%ld steps); reference self-consistency %.2e m\n",
              err, fast.steps, ref_err);
  EXPECT_LT(ref_err, 0.1);  // the reference must be 10x better than the 1 m it judges
  EXPECT_LT(err, 1.0);
}

}  // namespace
