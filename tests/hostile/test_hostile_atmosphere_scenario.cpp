// Hostile [force_model] atmosphere keys (issue #16): examples/leo-b1.toml with atmosphere =
// "nrlmsise00" and its space_weather key, edited key by key. Scenario-level errors name the file,
// the line of the key and its dotted name; a bad space-weather file is refused by its own reader
// (file, line, field) when the force model is built, before any run.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "sk/core/error.hpp"
#include "sk/io/scenario.hpp"
#include "tests/hostile/scenario_edit.hpp"
#include "sk/sim/force_model.hpp"

namespace {

using namespace sk;
using hostile::line_of;

const std::string weather = std::string(SK_SHARED_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2_snapshot_20200224.txt";

std::string leo_b1_with(const std::string& atmosphere_lines) {
  const std::string t = hostile::replaced(hostile::example_text("leo-b1.toml"), "atmosphere = \"exponential\"", atmosphere_lines);
  // The example's epoch (2026) is beyond the 2020 snapshot: move it into the file's span.
  return hostile::replaced(t, "epoch = \"2026-03-01T00:00:00\"", "epoch = \"2019-03-01T00:00:00\"");
}

void expect_refused(const std::string& text, const std::string& key, const std::string& needle, const std::string& message) {
  hostile::expect_scenario_refused(text, key, needle, message, "", hostile::MessageCheck::exact);
}

TEST(HostileAtmosphereScenario, ReadsNrlmsise00WithItsSpaceWeatherFile) {
  const sim::Scenario s = io::parse_scenario(leo_b1_with("atmosphere = \"nrlmsise00\"\nspace_weather = \"" + weather + "\""), "ok.toml");
  EXPECT_EQ(s.force_model.atmosphere, "nrlmsise00");
  EXPECT_EQ(s.force_model.space_weather, weather);
  // The other models stay selectable and take no file.
  for (const char* m : {"none", "exponential", "harris-priester"})
    EXPECT_EQ(io::parse_scenario(leo_b1_with(std::string("atmosphere = \"") + m + "\""), "ok.toml").force_model.atmosphere, m);
}

TEST(HostileAtmosphereScenario, RefusesMissingMisplacedAndMistypedKeys) {
  std::string t = leo_b1_with("atmosphere = \"nrlmsise00\"");
  expect_refused(t, "force_model.atmosphere", "atmosphere = \"nrlmsise00\"",
                 "\"nrlmsise00\" needs space_weather = \"<CSSI SpaceWeather-All file>\"");
  t = leo_b1_with("atmosphere = \"exponential\"\nspace_weather = \"sw.txt\"");
  expect_refused(t, "force_model.space_weather", "space_weather", "only for atmosphere = \"nrlmsise00\"");
  t = leo_b1_with("space_weather = \"sw.txt\"");
  expect_refused(t, "force_model.space_weather", "space_weather", "only for atmosphere = \"nrlmsise00\"");
  t = leo_b1_with("atmosphere = \"nrlmsise00\"\nspace_weather = 42");
  try {
    (void)io::parse_scenario(t, "bad.toml");
    FAIL() << "accepted a number";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "force_model.space_weather") << e.what();
    EXPECT_EQ(e.line(), line_of(t, "space_weather = 42")) << e.what();
  }
  t = leo_b1_with("atmosphere = \"msis\"");
  try {
    (void)io::parse_scenario(t, "bad.toml");
    FAIL() << "accepted an unknown model";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "force_model.atmosphere") << e.what();
    EXPECT_NE(std::string(e.what()).find("nrlmsise00"), std::string::npos) << e.what();
  }
}

// The file itself: missing, garbage, or not covering the run — refused when the force model is
// built (the start of `stationkeep run`), naming the file.
TEST(HostileAtmosphereScenario, RefusesBadOrShortSpaceWeatherFilesBeforeTheRun) {
  const auto build = [](const std::string& file, const Epoch& begin, const Epoch& end) {
    sim::ForceModelConfig f;
    f.gravity_degree = 2;
    f.gravity_order = 0;
    f.sun = f.moon = f.srp = false;
    f.atmosphere = "nrlmsise00";
    f.space_weather = file;
    (void)sim::build_force_model(f, "run.toml", begin, end);
  };
  const Epoch b = Epoch::from_calendar(2019, 3, 1), e = Epoch::from_calendar(2019, 4, 1);
  EXPECT_NO_THROW(build(weather, b, e));
  try {
    build("/nonexistent/sw.txt", b, e);
    FAIL();
  } catch (const InputError& x) {
    EXPECT_EQ(std::string(x.what()), "/nonexistent/sw.txt: cannot open space weather file: No such file or directory");
  }
  try {
    build(std::string(SK_SOURCE_DIR) + "/examples/leo-b1.toml", b, e);
    FAIL();
  } catch (const InputError& x) {
    EXPECT_EQ(x.line(), 9) << x.what();  // its first line that is not a comment
    EXPECT_EQ(x.key(), "DATATYPE") << x.what();
  }
  try {
    build(weather, Epoch::from_calendar(2020, 3, 1), Epoch::from_calendar(2020, 6, 1));
    FAIL();
  } catch (const InputError& x) {
    EXPECT_EQ(std::string(x.what()),
              "run.toml: key 'force_model.space_weather': the space weather file " + weather +
                  " serves NRLMSISE-00 from 1957-10-04T00:00:00 to 2020-04-06T23:59:59 UTC, the run needs "
                  "2020-03-01T00:00:00 to 2020-06-01T00:00:00");
  }
}

}  // namespace
