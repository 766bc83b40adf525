// Hostile [conjunctions] sections (issue #17 part 4): examples/geo-screening.toml edited key by key;
// every bad value is refused with the file, the line of the key and its dotted name, before any run;
// a bad catalogue file is refused with the catalogue file's own name and line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sk/core/error.hpp"
#include "sk/io/scenario.hpp"
#include "tests/hostile/scenario_edit.hpp"

namespace {

using namespace sk;
using hostile::line_of;

const std::string examples = std::string(SK_SOURCE_DIR) + "/examples";

std::string screening_example() { return hostile::example_text("geo-screening.toml"); }

std::string edited(const std::string& from, const std::string& to) {
  return hostile::replaced(screening_example(), from, to);
}

void expect_refused(const std::string& text, const std::string& key, const std::string& needle, const std::string& part) {
  hostile::expect_scenario_refused(text, key, needle, part, examples);
}

TEST(HostileConjunctionScenario, TheExampleReadsItsCatalogue) {
  const sim::Scenario s = io::parse_scenario(screening_example(), "geo-screening.toml", examples);
  ASSERT_TRUE(s.conjunctions.has_value());
  const sim::ConjunctionSettings& c = *s.conjunctions;
  EXPECT_EQ(c.catalogue.size(), 501u);  // 500 synthetic element sets and the planted ephemeris
  EXPECT_EQ(c.catalogue.back().object.name, "PLANTED-DEBRIS");
  EXPECT_EQ(c.catalogue.back().covariances.size(), 1u);
  EXPECT_DOUBLE_EQ(c.look_ahead, 7.0 * 86400.0);
  EXPECT_DOUBLE_EQ(c.volume.radial_m, 2000.0);
  EXPECT_DOUBLE_EQ(c.volume.cross_track_m, 25000.0);
  EXPECT_DOUBLE_EQ(c.hard_body_radius, 20.0);
  EXPECT_DOUBLE_EQ(c.pc_threshold, 1e-4);
  EXPECT_EQ(c.method, "foster");
  EXPECT_EQ(c.avoidance, "ptpm");
  EXPECT_DOUBLE_EQ(c.avoidance_pc_limit, 1e-6);
  EXPECT_DOUBLE_EQ(c.avoidance_max_acceleration, 6.7e-5);
  EXPECT_DOUBLE_EQ(c.avoidance_isp, 1500.0);
}

TEST(HostileConjunctionScenario, BadValuesAreRefusedWithTheirKey) {
  expect_refused(edited("look_ahead_days = 7 ", "look_ahead_days = 0 "), "conjunctions.look_ahead_days", "look_ahead_days = 0", "");
  expect_refused(edited("look_ahead_days = 7 ", "look_ahead_days = nan "), "conjunctions.look_ahead_days", "look_ahead_days = nan", "");
  expect_refused(edited("look_ahead_days = 7 ", "look_ahead_days = 1e9 "), "conjunctions.look_ahead_days", "look_ahead_days = 1e9", "");
  expect_refused(edited("look_ahead_days = 7 ", "look_ahead_days = 0.01 "), "conjunctions.look_ahead_days", "look_ahead_days = 0.01", "one hour");
  expect_refused(edited("look_ahead_days = 7 ", "look_ahead_days = \"a week\" "), "conjunctions.look_ahead_days", "look_ahead_days", "");
  expect_refused(edited("volume_m = [2000, 25000, 25000]", "volume_m = [2000, -1, 25000]"), "conjunctions.volume_m", "volume_m", "[1, 1e8]");
  expect_refused(edited("volume_m = [2000, 25000, 25000]", "volume_m = [2000, 25000]"), "conjunctions.volume_m", "volume_m", "");
  expect_refused(edited("volume_m = [2000, 25000, 25000]", "volume_m = [2000, nan, 25000]"), "conjunctions.volume_m", "volume_m", "");
  expect_refused(edited("hard_body_radius_m = 20 ", "hard_body_radius_m = 0 "), "conjunctions.hard_body_radius_m", "hard_body_radius_m = 0", "");
  expect_refused(edited("hard_body_radius_m = 20 ", "hard_body_radius_m = 1e6 "), "conjunctions.hard_body_radius_m", "hard_body_radius_m = 1e6", "");
  expect_refused(edited("pc_threshold = 1e-4 ", "pc_threshold = 1.5 "), "conjunctions.pc_threshold", "pc_threshold = 1.5", "");
  expect_refused(edited("pc_threshold = 1e-4 ", "pc_threshold = 0 "), "conjunctions.pc_threshold", "pc_threshold = 0", "");
  expect_refused(edited("method = \"foster\" ", "method = \"magic\" "), "conjunctions.method", "method = \"magic\"", "foster");
  expect_refused(edited("method = \"foster\" ", "method = \"foster\"\nfine_step_s = 900 "), "conjunctions.fine_step_s", "fine_step_s = 900", "coarse_step_s");
  expect_refused(edited("method = \"foster\" ", "method = \"foster\"\nvolume_shape = \"sphere\" "), "conjunctions.volume_shape", "volume_shape", "ellipsoid");
  expect_refused(edited("method = \"foster\" ", "method = \"foster\"\npc_treshold = 1e-3 "), "conjunctions.pc_treshold", "pc_treshold", "");
  expect_refused(edited("avoidance = \"ptpm\"", "avoidance = \"dodge\""), "conjunctions.avoidance", "avoidance = \"dodge\"", "ptpm");
  expect_refused(edited("avoidance_pc_limit = 1e-6 ", "avoidance_pc_limit = 1e-3 "), "conjunctions.avoidance_pc_limit",
                 "avoidance_pc_limit = 1e-3", "below pc_threshold");
  expect_refused(edited("avoidance_pc_limit = 1e-6 ", "avoidance_pc_limit = nan "), "conjunctions.avoidance_pc_limit",
                 "avoidance_pc_limit = nan", "");
  expect_refused(edited("avoidance_max_acceleration_mps2 = 6.7e-5", "avoidance_max_acceleration_mps2 = -1"),
                 "conjunctions.avoidance_max_acceleration_mps2", "avoidance_max_acceleration_mps2 = -1", "");
  expect_refused(edited("avoidance_isp_s = 1500 ", "avoidance_isp_s = 1e9 "), "conjunctions.avoidance_isp_s", "avoidance_isp_s = 1e9", "");
  // The screening cadence: hours, from 0 (every plan) to 60 days, and never longer than the look-ahead.
  for (const char* bad : {"-1", "nan", "1e9", "\"daily\""})
    expect_refused(edited("look_ahead_days = 7 ", std::string("look_ahead_days = 7\nscreening_interval_hours = ") + bad + " "),
                   "conjunctions.screening_interval_hours", "screening_interval_hours", "");
  expect_refused(edited("look_ahead_days = 7 ", "look_ahead_days = 7\nscreening_interval_hours = 169 "),
                 "conjunctions.screening_interval_hours", "screening_interval_hours", "must not exceed look_ahead_days");
  expect_refused(edited("catalogue = [\"conjunctions/geo-belt-500.tle\", \"conjunctions/planted-object.oem\"]", "catalogue = []"),
                 "conjunctions.catalogue", "catalogue = []", "no catalogue file");
  expect_refused(edited("catalogue = [\"conjunctions/geo-belt-500.tle\", \"conjunctions/planted-object.oem\"]", "catalogue = [3]"),
                 "conjunctions.catalogue", "catalogue = [3]", "");
}

// Issue #17 item 4: the fleet-pair screening distance, on examples/geo-fleet-2.toml with a
// [conjunctions] section that screens the fleet only; exact messages.
TEST(HostileConjunctionScenario, BadFleetScreeningDistancesAreRefusedWithTheirKey) {
  const std::string fleet = hostile::example_text("geo-fleet-2.toml");
  auto with = [&](const std::string& value) {
    return fleet + "\n[conjunctions]\ncatalogue = []\nfleet_screening_distance_m = " + value + "\n";
  };
  const sim::Scenario ok = io::parse_scenario(with("2000"), "fleet.toml", examples);
  ASSERT_TRUE(ok.conjunctions.has_value());
  EXPECT_DOUBLE_EQ(ok.conjunctions->fleet_screening_distance, 2000.0);
  EXPECT_TRUE(ok.conjunctions->catalogue.empty());
  const std::string key = "conjunctions.fleet_screening_distance_m", needle = "fleet_screening_distance_m";
  auto refused = [&](const std::string& value, const std::string& message) {
    hostile::expect_scenario_refused(with(value), key, needle, message, examples, hostile::MessageCheck::exact);
  };
  refused("\"far\"", "must be a number");
  refused("[1, 2]", "must be a number");
  refused("true", "must be a number");
  refused("nan", "must be a finite number");
  refused("inf", "must be a finite number");
  refused("-5", "value -5 outside [0, 1e+06]");
  refused("1e7", "value 1e+07 outside [0, 1e+06]");
  refused("0.5", "must be 0 (no fleet screening) or at least 1 m");
  // Without it (or at 0) the catalogue is needed again.
  hostile::expect_scenario_refused(with("0"), "conjunctions.catalogue", "catalogue = []",
                                   "no catalogue file: give one or more TLE, OMM or OEM files", examples,
                                   hostile::MessageCheck::exact);
  // One satellite is no fleet.
  expect_refused(edited("method = \"foster\" ", "method = \"foster\"\nfleet_screening_distance_m = 2000 "), key,
                 needle, "needs a fleet: the scenario has one satellite");
}

TEST(HostileConjunctionScenario, BadCatalogueFilesNameThemselves) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sk-hostile-conjunctions";
  std::filesystem::create_directories(dir);
  auto refused = [&](const std::string& name, const std::string& content, const std::string& part) {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << content;
    const std::string text = edited("catalogue = [\"conjunctions/geo-belt-500.tle\", \"conjunctions/planted-object.oem\"]",
                                    "catalogue = [\"" + path + "\"]");
    try {
      (void)io::parse_scenario(text, "bad.toml", examples);
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  refused("empty.tle", "", "empty");
  refused("garbage.tle", "\x01\x02 not a TLE\n", "");
  refused("checksum.tle",
          "1 28626U 05008A   06176.46683397 -.00000205  00000-0  10000-3 0  2191\n"
          "2 28626   0.0019 286.9433 0000335  13.7918  55.6504  1.00270176  4891\n",
          "checksum");
  refused("truncated.oem", "CCSDS_OEM_VERS = 2.0\nCREATION_DATE = 2010-01-01T00:00:00\nORIGINATOR = x\n\nMETA_START\nOBJECT_NAME = A\n", "");
  std::filesystem::remove_all(dir);
  // A file that is not there.
  const std::string missing = (dir / "missing.tle").string();
  try {
    (void)io::parse_scenario(edited("catalogue = [\"conjunctions/geo-belt-500.tle\", \"conjunctions/planted-object.oem\"]",
                                    "catalogue = [\"" + missing + "\"]"),
                             "bad.toml", examples);
    ADD_FAILURE() << "a missing catalogue file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

}  // namespace
