// Hostile [force_model] tides key (issue #16, leodrift): examples/leo-b1.toml with tides = ...
// The accepted values are "none" (default) and "solid_earth"; anything else is refused with the
// file, the line of the key and its dotted name.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "sk/core/error.hpp"
#include "sk/dynamics/solid_earth_tides.hpp"
#include "sk/io/scenario.hpp"
#include "sk/sim/force_model.hpp"

namespace {

using namespace sk;

std::string leo_b1_with(const std::string& lines) {
  std::ifstream in(std::string(SK_SOURCE_DIR) + "/examples/leo-b1.toml");
  std::ostringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  const std::string from = "atmosphere = \"exponential\"";
  const auto pos = t.find(from);
  EXPECT_NE(pos, std::string::npos);
  t.replace(pos, from.size(), from + "\n" + lines);
  return t;
}

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

TEST(HostileTidesScenario, ReadsTheTidesSwitchAndBuildsTheForce) {
  EXPECT_EQ(io::parse_scenario(leo_b1_with(""), "ok.toml").force_model.tides, "none");
  const sim::Scenario s = io::parse_scenario(leo_b1_with("tides = \"solid_earth\""), "ok.toml");
  EXPECT_EQ(s.force_model.tides, "solid_earth");
  sim::ForceModelConfig f = s.force_model;
  const sim::ForceModelEnvironment env = sim::build_force_model(f, "ok.toml", s.epoch, s.epoch + 86400.0);
  const Dynamics d = sim::make_dynamics(env, {});
  ASSERT_NE(d.find<SolidEarthTides>(), nullptr);
  EXPECT_EQ(d.find<SolidEarthTides>()->settings().radius, env.gravity_field->radius());
  // Without the switch there is no tide force; and the tides alone still load the ephemeris.
  f.tides = "none";
  EXPECT_EQ(sim::make_dynamics(sim::build_force_model(f, "ok.toml", s.epoch, s.epoch + 86400.0), {}).find<SolidEarthTides>(),
            nullptr);
  f.tides = "solid_earth";
  f.sun = f.moon = f.srp = false;
  f.atmosphere = "none";
  EXPECT_NE(sim::build_force_model(f, "ok.toml", s.epoch, s.epoch + 86400.0).ephemeris, nullptr);
}

TEST(HostileTidesScenario, RefusesUnknownValuesAndWrongTypes) {
  const std::string expected_list = "(expected one of \"none\", \"solid_earth\")";
  for (const std::string& value : {std::string("\"iers2010\""), std::string("\"\""), std::string("\"SOLID_EARTH\""),
                                   std::string("\"solid_earth \"")}) {
    const std::string t = leo_b1_with("tides = " + value);
    try {
      (void)io::parse_scenario(t, "bad.toml");
      FAIL() << "accepted " << value;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.toml");
      EXPECT_EQ(e.key(), "force_model.tides");
      EXPECT_EQ(e.line(), line_of(t, "tides ="));
      EXPECT_EQ(e.message(), "unknown value " + value + " " + expected_list) << e.what();
    }
  }
  for (const std::string& value : {std::string("true"), std::string("42"), std::string("nan"), std::string("[\"solid_earth\"]")}) {
    const std::string t = leo_b1_with("tides = " + value);
    try {
      (void)io::parse_scenario(t, "bad.toml");
      FAIL() << "accepted " << value;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "force_model.tides") << e.what();
      EXPECT_EQ(e.line(), line_of(t, "tides =")) << e.what();
      EXPECT_EQ(e.message(), "must be a string") << e.what();
    }
  }
  // Huge: a 5000-character value is refused like any unknown one.
  const std::string huge(5000, 'x');
  const std::string t = leo_b1_with("tides = \"" + huge + "\"");
  try {
    (void)io::parse_scenario(t, "bad.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "force_model.tides");
    EXPECT_EQ(e.message(), "unknown value \"" + huge + "\" " + expected_list);
  }
}

}  // namespace
