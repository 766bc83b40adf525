// The multipoint collocation solver (Lobatto IIIA, Kierzenka & Shampine 2001) on boundary-value
// problems with known solutions: a linear two-point problem (and its 4th-order convergence), both
// branches of Bratu's problem (closed form), an eigenvalue problem split into two regions, and an
// interior-point condition with a jump whose multiplier is unknown — the structure of the
// fuel-optimal avoidance manoeuvre of Dani 2022 §3.3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sk/cam/bvp_collocation.hpp"

namespace sk::cam {
namespace {

BvpRegionMesh uniform(double a, double b, int intervals, const std::function<VecXd(double)>& y) {
  BvpRegionMesh r;
  for (int i = 0; i <= intervals; ++i) {
    const double t = i == intervals ? b : a + (b - a) * i / intervals;
    r.t.push_back(t);
    r.y.push_back(y(t));
  }
  return r;
}

// y'' = −y, y(0) = 0, y(π/2) = 1: y = sin t.
BvpProblem harmonic() {
  BvpProblem p;
  p.dimension = 2;
  p.breakpoints = {0.0, std::numbers::pi / 2};
  p.rhs = [](int, double, const VecXd& y, const VecXd&) {
    VecXd d(2);
    d << y(1), -y(0);
    return d;
  };
  p.conditions = [](const std::vector<VecXd>& ya, const std::vector<VecXd>& yb, const VecXd&) {
    VecXd g(2);
    g << ya[0](0), yb[0](0) - 1.0;
    return g;
  };
  return p;
}

double max_error_sin(const BvpSolution& s) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.regions[0].t.size(); ++i) {
    e = std::max(e, std::abs(s.regions[0].y[i](0) - std::sin(s.regions[0].t[i])));
  }
  return e;
}

TEST(BvpCollocation, LinearProblemConvergesAtFourthOrder) {
  const BvpProblem p = harmonic();
  BvpOptions o;
  o.refine = false;
  double prev = 0.0;
  for (int n : {4, 8, 16, 32}) {
    BvpSolution g;
    g.parameters = VecXd(0);
    g.regions = {uniform(0.0, std::numbers::pi / 2, n, [](double) { return VecXd::Zero(2); })};
    const BvpSolution s = solve_bvp(p, g, o);
    ASSERT_TRUE(s.converged) << s.message;
    const double e = max_error_sin(s);
    if (prev > 0.0) {
      // Lobatto IIIA 3-stage is 4th order at the nodes: halving h divides the error by 2⁴ = 16
      // (14–18 allows for the pre-asymptotic terms on these coarse meshes).
      EXPECT_GT(prev / e, 14.0) << n;
      EXPECT_LT(prev / e, 18.0) << n;
    }
    prev = e;
  }
}

TEST(BvpCollocation, ResidualControlReachesTheRequestedAccuracy) {
  const BvpProblem p = harmonic();
  BvpOptions o;
  o.rel_tolerance = 1e-8;
  BvpSolution g;
  g.parameters = VecXd(0);
  g.regions = {uniform(0.0, std::numbers::pi / 2, 3, [](double) { return VecXd::Zero(2); })};
  const BvpSolution s = solve_bvp(p, g, o);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_GT(s.meshes, 1);  // three intervals are not enough: the mesh was refined
  // A residual of 1e-8 relative to |f| ≤ 1 over a span of π/2 bounds the global error by ~2e-8.
  EXPECT_LT(max_error_sin(s), 2e-8);
}

// Bratu: y'' + λ eʸ = 0, y(0) = y(1) = 0. y = −2 ln(cosh((x − ½)θ/2)/cosh(θ/4)) with
// θ = √(2λ) cosh(θ/4); for λ = 1 two roots θ (two solution branches).
double bratu_exact(double x, double theta) {
  return -2.0 * std::log(std::cosh((x - 0.5) * theta / 2.0) / std::cosh(theta / 4.0));
}

double bratu_theta(double lambda, double guess) {
  // Newton on θ − √(2λ) cosh(θ/4) = 0.
  double th = guess;
  for (int i = 0; i < 50; ++i) {
    const double f = th - std::sqrt(2.0 * lambda) * std::cosh(th / 4.0);
    const double d = 1.0 - std::sqrt(2.0 * lambda) * std::sinh(th / 4.0) / 4.0;
    th -= f / d;
  }
  return th;
}

TEST(BvpCollocation, BratuBothBranchesMatchTheClosedForm) {
  BvpProblem p;
  p.dimension = 2;
  p.breakpoints = {0.0, 1.0};
  p.rhs = [](int, double, const VecXd& y, const VecXd&) {
    VecXd d(2);
    d << y(1), -std::exp(y(0));
    return d;
  };
  p.jacobian = [](int, double, const VecXd& y, const VecXd&, MatXd& jy, MatXd&) {
    jy << 0.0, 1.0, -std::exp(y(0)), 0.0;
  };
  p.conditions = [](const std::vector<VecXd>& ya, const std::vector<VecXd>& yb, const VecXd&) {
    VecXd g(2);
    g << ya[0](0), yb[0](0);
    return g;
  };
  BvpOptions o;
  o.rel_tolerance = 1e-8;
  for (double amplitude : {0.1, 4.0}) {
    BvpSolution g;
    g.parameters = VecXd(0);
    g.regions = {uniform(0.0, 1.0, 10, [amplitude](double x) {
      VecXd y(2);
      y << 4.0 * amplitude * x * (1.0 - x), 4.0 * amplitude * (1.0 - 2.0 * x);
      return y;
    })};
    const BvpSolution s = solve_bvp(p, g, o);
    ASSERT_TRUE(s.converged) << s.message;
    const double theta = bratu_theta(1.0, amplitude < 1.0 ? 1.5 : 11.0);
    double e = 0.0;
    for (std::size_t i = 0; i < s.regions[0].t.size(); ++i) {
      e = std::max(e, std::abs(s.regions[0].y[i](0) - bratu_exact(s.regions[0].t[i], theta)));
    }
    const double peak = bratu_exact(0.5, theta);
    std::printf("Bratu lambda = 1, theta %.10f: y(1/2) = %.8f, %d intervals, max error %.2e\n", theta, peak,
                s.intervals(), e);
    // Lower branch y(½) ≈ 0.14, upper ≈ 4.08: the guess decides the branch.
    EXPECT_NEAR(bvp_evaluate(p, s, 0, 0.5)(0), peak, 1e-6 * std::max(1.0, peak));
    // Residual 1e-8 relative to |f| (up to e⁴ ≈ 60 on the upper branch) over a unit span.
    EXPECT_LT(e, 1e-7 * std::max(1.0, peak));
  }
}

// y'' + p y = 0 on [0, π] in two regions split at π/2, y(0) = 0, y'(0) = 1, y(π) = 0: the
// lowest eigenvalue p = 1 with y = sin t, found from p = 1.3.
TEST(BvpCollocation, UnknownParameterAcrossTwoRegions) {
  BvpProblem p;
  p.dimension = 2;
  p.parameters = 1;
  p.breakpoints = {0.0, std::numbers::pi / 2, std::numbers::pi};
  p.rhs = [](int, double, const VecXd& y, const VecXd& q) {
    VecXd d(2);
    d << y(1), -q(0) * y(0);
    return d;
  };
  p.conditions = [](const std::vector<VecXd>& ya, const std::vector<VecXd>& yb, const VecXd&) {
    VecXd g(5);
    g << ya[0](0), ya[0](1) - 1.0, ya[1](0) - yb[0](0), ya[1](1) - yb[0](1), yb[1](0);
    return g;
  };
  BvpSolution g;
  g.parameters = VecXd::Constant(1, 1.3);
  const auto guess = [](double t) {
    VecXd y(2);
    y << 0.8 * std::sin(t), 0.8 * std::cos(t);
    return y;
  };
  g.regions = {uniform(0.0, std::numbers::pi / 2, 5, guess), uniform(std::numbers::pi / 2, std::numbers::pi, 5, guess)};
  BvpOptions o;
  o.rel_tolerance = 1e-8;
  const BvpSolution s = solve_bvp(p, g, o);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_NEAR(s.parameters(0), 1.0, 1e-8);  // the 4th-order node accuracy at this residual level
  EXPECT_NEAR(bvp_evaluate(p, s, 1, 2.0)(0), std::sin(2.0), 1e-7);
}

// An interior-point condition with a jump of unknown multiplier, as at TCA in Dani 2022 §2.7:
// y'' = −y on [0, 1] and [1, 2], y(0) = 0, y(1) = 1 (interior condition), y continuous and
// y'(1⁺) = y'(1⁻) − ν at t = 1, y(2) = 0. Solution y = sin t/sin 1, then sin(2 − t)/sin 1, and
// ν = 2 cot 1.
TEST(BvpCollocation, InteriorPointConditionWithUnknownJumpMultiplier) {
  BvpProblem p;
  p.dimension = 2;
  p.parameters = 1;
  p.breakpoints = {0.0, 1.0, 2.0};
  p.rhs = [](int, double, const VecXd& y, const VecXd&) {
    VecXd d(2);
    d << y(1), -y(0);
    return d;
  };
  p.conditions = [](const std::vector<VecXd>& ya, const std::vector<VecXd>& yb, const VecXd& q) {
    VecXd g(5);
    g << ya[0](0), yb[0](0) - 1.0, ya[1](0) - yb[0](0), ya[1](1) - (yb[0](1) - q(0)), yb[1](0);
    return g;
  };
  BvpSolution g;
  g.parameters = VecXd::Zero(1);
  g.regions = {uniform(0.0, 1.0, 4, [](double) { return VecXd::Zero(2); }),
               uniform(1.0, 2.0, 4, [](double) { return VecXd::Zero(2); })};
  BvpOptions o;
  o.rel_tolerance = 1e-9;
  const BvpSolution s = solve_bvp(p, g, o);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_NEAR(s.parameters(0), 2.0 / std::tan(1.0), 1e-8);
  EXPECT_NEAR(bvp_evaluate(p, s, 1, 1.5)(0), std::sin(0.5) / std::sin(1.0), 1e-8);
  EXPECT_NEAR(bvp_evaluate(p, s, 0, 0.5)(0), std::sin(0.5) / std::sin(1.0), 1e-8);
}

}  // namespace
}  // namespace sk::cam
