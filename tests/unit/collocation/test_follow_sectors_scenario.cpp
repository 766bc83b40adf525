// The scenario keys of rational-rectangle follower windows ([satellite.strategy.follow]:
// e_sector, e_sector_phase_deg, i_sector_rad, i_sector_phase_deg, final_sector_scale, dl_upper_rad,
// final_dl_upper_rad; de Bruijn 2017 Table 5.6) in examples/geo-fleet-rational.toml: what they
// give, and every refusal with its exact message naming the file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/io/scenario.hpp"

namespace {

using sk::constants::deg;

std::string example() {
  std::ifstream in(std::string(SK_SOURCE_DIR) + "/examples/geo-fleet-rational.toml");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return pos == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

// The message of parsing the example with `from` (in the follow table) replaced by `to`.
std::string message(const std::string& from, const std::string& to) {
  std::string text = example();
  const auto at = text.find("[satellite.strategy.follow]");
  const auto pos = text.find(from, at);
  if (pos == std::string::npos) return "no '" + from + "'";
  text.replace(pos, from.size(), to);
  try {
    sk::io::parse_scenario(text, "f.toml");
  } catch (const sk::InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(FollowSectorsScenario, ReadsTheRationalWindowsOfTable5_6) {
  const sk::sim::Scenario s = sk::io::parse_scenario(example(), "f.toml");
  ASSERT_EQ(s.satellites.size(), 2u);
  ASSERT_TRUE(s.satellites[1].follow.has_value());
  const auto& w = *s.satellites[1].follow;
  ASSERT_TRUE(w.e_sector && w.i_sector);
  EXPECT_EQ(w.e_sector->radius_min, 3.5e-4);
  EXPECT_EQ(w.e_sector->radius_max, 4.5e-4);
  EXPECT_NEAR(w.e_sector->phase_centre, -100.4 * deg, 1e-12);
  EXPECT_NEAR(w.e_sector->phase_half_width, 7.15 * deg, 1e-12);
  EXPECT_NEAR(w.i_sector->phase_centre, 40.0 * deg, 1e-12);
  EXPECT_EQ(w.final_sector_scale, 0.5);
  EXPECT_EQ(w.dl_upper, 1.75e-4);
  EXPECT_EQ(w.dl_lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(w.final_dl_upper, 4.375e-5);
  EXPECT_EQ(w.e_radius, 0.0);
}

TEST(FollowSectorsScenario, RefusesBadSectorKeysWithFileLineAndKey) {
  const std::string t = example();
  const int radii = line_of(t, "e_sector = [3.5e-4, 4.5e-4]");
  const std::string at = "f.toml:" + std::to_string(radii) + ": key 'satellite[1].strategy.follow.";
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = [4.5e-4, 3.5e-4]"),
            at + "e_sector': needs [smallest, largest] with 0 < smallest < largest <= 1e-2");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = [3.5e-4, nan]"), at + "e_sector': must be finite");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = [3.5e-4, 1e308]"),
            at + "e_sector': needs [smallest, largest] with 0 < smallest < largest <= 1e-2");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = \"x\""), at + "e_sector': must be an array of two numbers");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = [4.47e-4, 4.5e-4]"),
            at + "e_sector': the chord replacing the inner arc leaves the outer arc: widen the radii or narrow the phases");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = [3.5e-4, 4.5e-4]\ne_radius = 5e-5"),
            at + "e_sector': give e_sector or e_offset/e_radius, not both");
  EXPECT_EQ(message("e_sector_phase_deg = [-107.55, -93.25]\n", ""), at + "e_sector': needs e_sector_phase_deg as well");
  EXPECT_EQ(message("e_sector_phase_deg = [-107.55, -93.25]", "e_sector_phase_deg = [-107.55, 100.0]"),
            "f.toml:" + std::to_string(radii + 1) +
                ": key 'satellite[1].strategy.follow.e_sector_phase_deg': needs [lowest, highest] in degrees within ±360°, "
                "lowest < highest, less than 180° apart");
  const int scale = line_of(t, "final_sector_scale = 0.5");
  EXPECT_EQ(message("final_sector_scale = 0.5", "final_sector_scale = 2.0"),
            "f.toml:" + std::to_string(scale) + ": key 'satellite[1].strategy.follow.final_sector_scale': value 2 outside [0, 1]");
  const int upper = line_of(t, "dl_upper_rad = 1.75e-4");
  EXPECT_EQ(message("dl_upper_rad = 1.75e-4", "dl_upper_rad = -1e-4"),
            "f.toml:" + std::to_string(upper) + ": key 'satellite[1].strategy.follow.dl_upper_rad': value -0.0001 outside (0, 0.1]");
  EXPECT_EQ(message("dl_upper_rad = 1.75e-4", "dl_upper_rad = 1.75e-4\ndl_tolerance_rad = 1e-4"),
            "f.toml:" + std::to_string(upper) +
                ": key 'satellite[1].strategy.follow.dl_upper_rad': give dl_upper_rad or dl_tolerance_rad/dl_window_rad, not both");
}

}  // namespace
