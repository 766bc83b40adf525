// The conjunction pipeline's pieces (sk/sim/conjunction_pipeline.hpp). Truths: (1) on a circular
// orbit the two-body propagation of a covariance is the Clohessy–Wiltshire one (Clohessy and
// Wiltshire 1960, the linearisation of two-body motion about a circular orbit), after turning the
// covariance's RTN-axes velocities into the rotating frame's and back; (2) a prediction's radius
// bounds hold every radius of the prediction.
#include <gtest/gtest.h>

#include <cmath>

#include "sk/conjunction/two_body.hpp"
#include "sk/core/constants.hpp"
#include "sk/sim/conjunction_pipeline.hpp"
#include "sk/sim/scenario.hpp"

namespace sk::sim::detail {
namespace {

Mat6d clohessy_wiltshire(double n, double t) {
  const double c = std::cos(n * t), s = std::sin(n * t);
  Mat6d p = Mat6d::Zero();
  // x radial, y along-track, z cross-track; velocities relative to the rotating frame.
  p.row(0) << 4 - 3 * c, 0, 0, s / n, 2 / n * (1 - c), 0;
  p.row(1) << 6 * (s - n * t), 1, 0, -2 / n * (1 - c), (4 * s - 3 * n * t) / n, 0;
  p.row(2) << 0, 0, c, 0, 0, s / n;
  p.row(3) << 3 * n * s, 0, 0, c, 2 * s, 0;
  p.row(4) << -6 * n * (1 - c), 0, 0, -2 * s, 4 * c - 3, 0;
  p.row(5) << 0, 0, -n * s, 0, 0, c;
  return p;
}

TEST(ConjunctionPipeline, CovariancePropagationIsClohessyWiltshireOnACircularOrbit) {
  const double r = 42164e3, n = std::sqrt(constants::gm_earth / (r * r * r));
  const Vec6d x0 = (Vec6d() << r, 0, 0, 0, n * r, 0).finished();
  const Mat6d c0 = table_2_5_od_covariance();
  // δv_rotating = δv_axes − ω × δr, ω = n N̂: in (R, T, N), ω × δr = (−n δT, n δR, 0).
  Mat6d k = Mat6d::Identity();
  k(3, 1) = n;
  k(4, 0) = -n;
  Mat6d k_inverse = Mat6d::Identity();
  k_inverse(3, 1) = -n;
  k_inverse(4, 0) = n;
  for (double days : {0.5, 3.0, 7.0}) {
    const double t = days * 86400.0;
    const Epoch e0 = Epoch::from_calendar(2010, 7, 19, 10);
    const Vec6d xt = conjunction::propagate_two_body(x0, t);
    const Mat6d ours = propagate_covariance_rtn(c0, x0, e0, xt, e0 + t);
    const Mat6d m = k_inverse * clohessy_wiltshire(n, t) * k;
    const Mat6d expected = m * c0 * m.transpose();
    // The linearisation about the circular orbit differs from the exact two-body transition by
    // O(|δx|/r): 1e-5 for these metre-level deviations over 42,164 km.
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(ours(i, j), expected(i, j), 1e-5 * std::sqrt(expected(i, i) * expected(j, j)) + 1e-14)
            << days << " d, element " << i << "," << j;
    // The in-track variance grows as (3 n t σ_a / 2)² from the semi-major-axis uncertainty.
    EXPECT_GT(ours(1, 1), c0(1, 1));
  }
}

class CircularPrediction final : public maneuver::TrajectoryPrediction {
 public:
  Epoch begin() const override { return Epoch::from_calendar(2010, 1, 1); }
  Epoch end() const override { return begin() + 86400.0; }
  Vec6d state(const Epoch& t) const override {
    const double r = 7000e3 + 50e3 * std::sin(2e-4 * (t - begin())), a = 1e-3 * (t - begin());
    return (Vec6d() << r * std::cos(a), r * std::sin(a), 0, 0, 0, 0).finished();
  }
};

TEST(ConjunctionPipeline, PredictionRadiusBoundsHoldEveryRadius) {
  const auto prediction = std::make_shared<CircularPrediction>();
  const PredictionTrajectory trajectory(prediction);
  const auto [lo, hi] = trajectory.radius_bounds(prediction->begin(), prediction->end());
  for (double t = 0; t <= 86400.0; t += 7.0) {
    const double radius = prediction->state(prediction->begin() + t).head<3>().norm();
    EXPECT_GE(radius, lo);
    EXPECT_LE(radius, hi);
  }
  EXPECT_LT(hi - lo, 100e3 + 2 * conjunction::ephemeris_radius_margin_m + 1.0);
}

}  // namespace
}  // namespace sk::sim::detail
