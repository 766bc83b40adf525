// The convex planner's LP method ([strategy.convex] lp_method, de Bruijn 2017 §4.3 solved by CLP):
// the key reads to the setting, bad values are refused with file, line and key, and the
// interior-point method gives a plan of the same optimal cost as the dual simplex (the two solve the
// same LP; only the point chosen on the optimal face may differ).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>

#include "sk/core/error.hpp"
#include "sk/geo/convex_station_keeping.hpp"
#include "sk/io/scenario.hpp"
#include "sk/maneuver/thruster_layout.hpp"
#include "slot_centre_environment.hpp"

namespace sk {
namespace {

std::string example_text(const std::string& name) {
  std::ifstream in(std::string(SK_SOURCE_DIR) + "/examples/" + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// geo-convex-ref.toml with `line` added after "[strategy.convex]".
std::string with_line(const std::string& line) {
  std::string t = example_text("geo-convex-ref.toml");
  const std::string anchor = "[strategy.convex]\n";
  const auto pos = t.find(anchor);
  EXPECT_NE(pos, std::string::npos);
  return t.insert(pos + anchor.size(), line + "\n");
}

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

geo::ConvexSettings convex_of(const std::string& text) {
  const sim::Scenario s = io::parse_scenario(text, "lp.toml");
  return std::get<geo::ConvexSettings>(s.satellites.at(0).planner);
}

void expect_refused(const std::string& line, const std::string& message) {
  const std::string text = with_line(line);
  try {
    io::parse_scenario(text, "bad.toml");
    FAIL() << "accepted " << line;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.toml");
    EXPECT_EQ(e.line(), line_of(text, line)) << e.what();
    EXPECT_EQ(e.key(), "strategy.convex.lp_method") << e.what();
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(ConvexLpMethod, KeyReadsToTheSetting) {
  using Method = optim::LpSolverOptions::Method;
  EXPECT_EQ(convex_of(example_text("geo-convex-ref.toml")).lp_method, Method::dual_simplex);  // default
  EXPECT_EQ(convex_of(with_line("lp_method = \"dual_simplex\"")).lp_method, Method::dual_simplex);
  EXPECT_EQ(convex_of(with_line("lp_method = \"primal_simplex\"")).lp_method, Method::primal_simplex);
  EXPECT_EQ(convex_of(with_line("lp_method = \"barrier\"")).lp_method, Method::barrier);
  EXPECT_EQ(convex_of(with_line("lp_method = \"barrier_no_crossover\"")).lp_method, Method::barrier_no_crossover);
}

TEST(ConvexLpMethod, BadValuesNameFileLineAndKey) {
  const std::string expected =
      "unknown value \"mosek\" (expected one of \"dual_simplex\", \"primal_simplex\", \"barrier\", "
      "\"barrier_no_crossover\")";
  expect_refused("lp_method = \"mosek\"", expected);                      // unknown value
  expect_refused("lp_method = \"\\u0007barrier\"", "control characters");  // garbage
  expect_refused("lp_method = 3", "must be a string");                    // wrong type
  expect_refused("lp_method = [\"barrier\"]", "must be a string");        // wrong type (array)
  expect_refused("lp_method = \"Barrier\"", "unknown value \"Barrier\"");  // names are exact
}

TEST(ConvexLpMethod, OnlyReadWithTheConvexPlanner) {
  // An lp_method under the conventional planner is an unknown key of an unread table.
  std::string t = example_text("geo-default.toml");
  EXPECT_EQ(t.find("[strategy.convex]"), std::string::npos);
  const auto pos = t.find("[strategy]\n");
  ASSERT_NE(pos, std::string::npos);
  const auto next = t.find("\n[", pos + 1);
  t.insert(next + 1, "[strategy.convex]\nlp_method = \"barrier\"\n");
  EXPECT_THROW(io::parse_scenario(t, "bad.toml"), InputError);
}

// One day, unperturbed, i = (8.8, −1.2)e-4 to zero (test_convex_planner's closed-form case,
// n a |Δi| up to the ZOH factor): the interior point and the dual simplex reach the same LP optimum
// (objective to 1e-6 relative, the barrier's duality-gap tolerance on this scaling) and meet the target.
TEST(ConvexLpMethod, InteriorPointPlanHasTheSimplexOptimum) {
  geo::ConvexProblem p;
  p.start = geo::test::t0;
  p.step = 1080.0;
  p.steps = 80;
  p.constraint_enforcement_ratio = 10;
  p.thrusters = maneuver::reference_layout(10.0, 0.1, 290.0);
  p.mass = 3000.0;
  p.mean_elements = false;
  p.initial_elements << 0.0, 0.0, 0.0, 8.8e-4, -1.2e-4, 0.0;
  p.final_targets.inclination = [](const Epoch&) { return Eigen::Vector2d::Zero(); };
  const auto env = geo::test::constant_acceleration(Vec3d::Zero(), 0.3);
  optim::LpSolverOptions interior;
  interior.method = optim::LpSolverOptions::Method::barrier_no_crossover;
  geo::ConvexPlanner simplex_planner, interior_planner(interior);
  const auto a = simplex_planner.solve(p, env);
  const auto b = interior_planner.solve(p, env);
  ASSERT_EQ(a.status, optim::LpStatus::optimal);
  ASSERT_EQ(b.status, optim::LpStatus::optimal);
  EXPECT_FALSE(b.barrier_fallback);
  EXPECT_NEAR(b.cost, a.cost, 1e-6 * a.cost);
  EXPECT_NEAR(b.delta_v, a.delta_v, 1e-6 * a.delta_v);
  EXPECT_NEAR(b.predicted_elements.back()(3), 0.0, 1e-9);
  EXPECT_NEAR(b.predicted_elements.back()(4), 0.0, 1e-9);
  int firing_a = 0, firing_b = 0;
  for (const auto& f : a.fraction)
    for (double x : f) firing_a += x > 1e-7;
  for (const auto& f : b.fraction)
    for (double x : f) firing_b += x > 1e-7;
  std::printf("one-day Δi: simplex ΔV %.6f m/s on %d intervals, interior point %.6f m/s on %d\n", a.delta_v,
              firing_a, b.delta_v, firing_b);
}

}  // namespace
}  // namespace sk
