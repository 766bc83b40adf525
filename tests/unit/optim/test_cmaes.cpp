// CMA-ES after Hansen 2016 (sk/optim/cmaes.hpp) on the standard functions of its tutorial and of
// Hansen & Ostermeier 2001: the sphere Σx², the ellipsoid Σ 10^(6(i−1)/(n−1)) x_i² (condition 1e6)
// and Rosenbrock Σ 100(x_i² − x_{i+1})² + (x_i − 1)², whose optima are known (0 at 0, 0 at 0, 0 at
// 1). Typical evaluation counts, n = 10, default λ = 10, to f = 1e-10: the sphere converges
// log-linearly in about 1e3 evaluations; the ellipsoid needs the covariance learnt first, of the order
// of 10 n² generations' worth of rank-μ updates, so 5 to 10 times the sphere's; Rosenbrock about as
// many as the ellipsoid (Hansen & Ostermeier 2001 Fig. 5 and 8 show these magnitudes; their exact
// tables were not at hand, so the bands below are a factor ≈ 2 wide around the counts the
// magnitudes give, and the test prints the counts).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/optim/cmaes.hpp"

namespace {

using namespace sk;
using namespace sk::optim;

double sphere(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return s;
}
double ellipsoid(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  double s = 0;
  for (std::size_t i = 0; i < x.size(); ++i) s += std::pow(10.0, 6.0 * static_cast<double>(i) / (n - 1)) * x[i] * x[i];
  return s;
}
double rosenbrock(const std::vector<double>& x) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    s += 100 * (x[i] * x[i] - x[i + 1]) * (x[i] * x[i] - x[i + 1]) + (x[i] - 1) * (x[i] - 1);
  return s;
}

CmaesSettings to_1e_minus_10(std::uint64_t seed) {
  CmaesSettings s;
  s.sigma0 = 0.5;
  s.stop_fitness = 1e-10;
  s.tol_x = 0;
  s.tol_fun = 0;
  s.seed = seed;
  return s;
}

TEST(Cmaes, SphereConvergesToTheOriginInAboutAThousandEvaluations) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const CmaesResult r = cmaes_minimize(sphere, std::vector<double>(10, 1.0), to_1e_minus_10(seed));
    std::printf("sphere n=10 seed %llu: %d evaluations, f %.2e\n", static_cast<unsigned long long>(seed), r.evaluations, r.f);
    EXPECT_EQ(r.stop_reason, "stop_fitness");
    EXPECT_LT(r.f, 1e-10);
    for (double v : r.x) EXPECT_LT(std::abs(v), 1e-4);
    EXPECT_GT(r.evaluations, 600);
    EXPECT_LT(r.evaluations, 2000);
  }
}

TEST(Cmaes, EllipsoidNeedsTheCovarianceLearntFirst) {
  int sphere_evals = cmaes_minimize(sphere, std::vector<double>(10, 1.0), to_1e_minus_10(7)).evaluations;
  const CmaesResult r = cmaes_minimize(ellipsoid, std::vector<double>(10, 1.0), to_1e_minus_10(7));
  std::printf("ellipsoid n=10: %d evaluations (sphere %d), f %.2e\n", r.evaluations, sphere_evals, r.f);
  EXPECT_EQ(r.stop_reason, "stop_fitness");
  for (double v : r.x) EXPECT_LT(std::abs(v), 1e-4);
  EXPECT_GT(r.evaluations, 3 * sphere_evals);
  EXPECT_LT(r.evaluations, 15 * sphere_evals);
}

TEST(Cmaes, RosenbrockFindsTheValleyEnd) {
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const CmaesResult r = cmaes_minimize(rosenbrock, std::vector<double>(10, 0.0), to_1e_minus_10(seed));
    std::printf("rosenbrock n=10 seed %llu: %d evaluations, f %.2e\n", static_cast<unsigned long long>(seed), r.evaluations, r.f);
    if (r.f < 1e-10) {
      ++found;
      for (double v : r.x) EXPECT_NEAR(v, 1.0, 1e-4);
      EXPECT_GT(r.evaluations, 2500);
      EXPECT_LT(r.evaluations, 15000);
    }
  }
  // The local minimum near x_1 = −1 catches a few runs in ten dimensions (Hansen's tutorial):
  // at least three of four seeds reach the global one.
  EXPECT_GE(found, 3);
}

TEST(Cmaes, DeterministicWithASeedAndRespectsTheBounds) {
  CmaesSettings s = to_1e_minus_10(11);
  const CmaesResult a = cmaes_minimize(rosenbrock, std::vector<double>(4, 0.0), s);
  const CmaesResult b = cmaes_minimize(rosenbrock, std::vector<double>(4, 0.0), s);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.x, b.x);
  s.seed = 12;
  const CmaesResult c = cmaes_minimize(rosenbrock, std::vector<double>(4, 0.0), s);
  EXPECT_NE(a.x, c.x);
  // The sphere shifted to (2, 2, 2) inside the box [−1, 1]³: the optimum is the corner (1, 1, 1).
  CmaesSettings bs;
  bs.lower = std::vector<double>(3, -1.0);
  bs.upper = std::vector<double>(3, 1.0);
  bs.max_evaluations = 3000;
  const auto shifted = [](const std::vector<double>& x) {
    double v = 0;
    for (double xi : x) v += (xi - 2) * (xi - 2);
    return v;
  };
  const CmaesResult r = cmaes_minimize(shifted, std::vector<double>(3, 0.0), bs);
  for (double v : r.x) {
    EXPECT_LE(v, 1.0);
    EXPECT_NEAR(v, 1.0, 1e-6);
  }
  EXPECT_NEAR(r.f, 3.0, 1e-10);
}

TEST(Cmaes, RefusesBadSettingsAndNaN) {
  const auto message = [](const std::vector<double>& x0, const CmaesSettings& s) {
    try {
      (void)cmaes_minimize(sphere, x0, s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CmaesSettings s;
  EXPECT_EQ(message({}, s), "CMA-ES: the start point is empty");
  EXPECT_EQ(message({std::nan("")}, s), "CMA-ES: the start point must be finite");
  s.sigma0 = 0;
  EXPECT_EQ(message({1.0}, s), "CMA-ES: sigma0 must be positive and finite");
  s = {};
  s.population = 1;
  EXPECT_EQ(message({1.0}, s), "CMA-ES: the population must be 0 (default) or at least 2");
  s = {};
  s.lower = std::vector<double>{0.0};
  EXPECT_EQ(message({1.0}, s), "CMA-ES: give both lower and upper bounds or neither");
  s.upper = std::vector<double>{0.0};
  EXPECT_EQ(message({1.0}, s), "CMA-ES: bound 0 needs finite lower < upper");
  s.upper = std::vector<double>{1.0, 2.0};
  EXPECT_EQ(message({1.0}, s), "CMA-ES: the bounds must have the dimension of the start point");
  EXPECT_THROW((void)cmaes_minimize([](const std::vector<double>&) { return std::nan(""); }, {1.0, 2.0}), NumericalError);
}

}  // namespace
