// Simulated-dynamics Monte Carlo: reproducibility (same result for any thread count), the
// interval with and without hits, and the option checks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sk/conjunction/sdmc.hpp"
#include "sk/core/error.hpp"

namespace sk::conjunction {
namespace {

// A LEO crossing (7.5 km/s, 90° crossing angle) with a 30 m miss and 100 m position σ.
void leo_pair(ObjectState& p, ObjectState& s) {
  const double r = 7000e3, v = std::sqrt(3.986004415e14 / r);
  p.state << r, 0, 0, 0, v, 0;
  s.state << r, 30.0, 0, 0, 0, v;
  p.covariance = Mat6d::Zero();
  s.covariance = Mat6d::Zero();
  p.covariance.topLeftCorner<3, 3>() = Mat3d::Identity() * 1e4;
  s.covariance.topLeftCorner<3, 3>() = Mat3d::Identity() * 1e4;
}

TEST(ConjunctionSdmc, SameResultForAnyThreadCount) {
  ObjectState p, s;
  leo_pair(p, s);
  SdmcOptions o;
  o.max_samples = 20000;
  o.span_s = std::make_pair(-1.0, 1.0);
  o.threads = 1;
  const SdmcResult one = pc_sdmc(p, s, 20.0, o);
  o.threads = 3;
  const SdmcResult three = pc_sdmc(p, s, 20.0, o);
  EXPECT_EQ(one.hits, three.hits);
  EXPECT_EQ(one.pc, three.pc);  // bitwise: blocks are summed in order
  EXPECT_EQ(one.lower, three.lower);
  o.seed += 1;
  EXPECT_NE(pc_sdmc(p, s, 20.0, o).hits, one.hits);
}

TEST(ConjunctionSdmc, ProgressRisesToOneAndChangesNothing) {
  ObjectState p, s;
  leo_pair(p, s);
  SdmcOptions o;
  o.max_samples = 200000;
  o.span_s = std::make_pair(-1.0, 1.0);
  o.threads = 2;
  const SdmcResult plain = pc_sdmc(p, s, 20.0, o);
  std::vector<double> seen;
  o.progress = [&](double f) { seen.push_back(f); };
  const SdmcResult watched = pc_sdmc(p, s, 20.0, o);
  EXPECT_EQ(plain.pc, watched.pc);
  EXPECT_EQ(plain.hits, watched.hits);
  ASSERT_GE(seen.size(), 2u);
  for (std::size_t k = 1; k < seen.size(); ++k) EXPECT_GE(seen[k], seen[k - 1]);
  EXPECT_GT(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
}

TEST(ConjunctionSdmc, IntervalHoldsTheEstimateAndZeroHitsGiveTheWilsonBound) {
  ObjectState p, s;
  leo_pair(p, s);
  SdmcOptions o;
  o.max_samples = 4000;
  o.span_s = std::make_pair(-1.0, 1.0);
  const SdmcResult r = pc_sdmc(p, s, 20.0, o);
  EXPECT_GT(r.hits, 0u);
  EXPECT_LE(r.lower, r.pc);
  EXPECT_GE(r.upper, r.pc);
  // A 1 mm radius: no hit in 4000 samples; Wilson's 0-of-n upper bound z²/(n + z²).
  o.importance_sampling = false;
  const SdmcResult none = pc_sdmc(p, s, 1e-3, o);
  EXPECT_EQ(none.hits, 0u);
  EXPECT_EQ(none.pc, 0.0);
  EXPECT_EQ(none.lower, 0.0);
  const double z2 = 1.959963984540054 * 1.959963984540054;
  EXPECT_NEAR(none.upper, z2 / (4000 + z2), 1e-15);
}

TEST(ConjunctionSdmc, RelativeAccuracyStopsEarly) {
  ObjectState p, s;
  leo_pair(p, s);
  SdmcOptions o;
  o.max_samples = 10'000'000;
  o.rel_accuracy = 0.2;
  o.span_s = std::make_pair(-1.0, 1.0);
  const SdmcResult r = pc_sdmc(p, s, 20.0, o);
  EXPECT_LT(r.samples, o.max_samples);
  EXPECT_LE(0.5 * (r.upper - r.lower), 0.2 * r.pc);
}

TEST(ConjunctionSdmc, RefusesBadOptions) {
  ObjectState p, s;
  leo_pair(p, s);
  SdmcOptions o;
  o.max_samples = 0;
  try {
    pc_sdmc(p, s, 20.0, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "0 simulated-dynamics Monte Carlo samples: give 1 to 1000000000");
  }
  o.max_samples = 10;
  o.rel_accuracy = std::nan("");
  try {
    pc_sdmc(p, s, 20.0, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "relative accuracy nan: give a number in [0, 1) (0: exactly the sample count)");
  }
  o.rel_accuracy = 0.0;
  EXPECT_THROW(pc_sdmc(p, s, -1.0, o), NumericalError);
}

}  // namespace
}  // namespace sk::conjunction
