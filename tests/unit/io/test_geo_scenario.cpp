// GEO scenario reader: the embedded default equals examples/geo-default.toml byte for byte and
// carries the seed-002 values (Tables 4.3, 4.4, Fig. 4.3); bad files are rejected with file, line
// and key named.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/io/geo_scenario.hpp"

namespace sk::io {
namespace {

using constants::deg;

std::string example_text(const std::string& name = "geo-default.toml") {
  std::ifstream in(std::string(SK_SOURCE_DIR) + "/examples/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GeoScenario, EmbeddedDefaultIsTheExampleFile) {
  const std::string file = example_text();
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(std::string(default_geo_scenario_text()), file);
}

TEST(GeoScenario, DefaultCarriesTheSeed002Values) {
  const sim::GeoScenario s = default_geo_scenario();
  EXPECT_EQ(s.name, "geo-default");
  EXPECT_EQ(s.epoch.to_iso(), "2010-03-01T10:00:00.000");
  EXPECT_DOUBLE_EQ(s.duration, 364 * 86400.0);
  EXPECT_DOUBLE_EQ(s.slot.longitude, 19.2 * deg);
  EXPECT_DOUBLE_EQ(s.slot.longitude_half_width, 0.1 * deg);
  EXPECT_DOUBLE_EQ(s.initial_elements.dn, -6.9e-9);  // Table 4.3
  EXPECT_DOUBLE_EQ(s.initial_elements.ex, -8.9e-5);
  EXPECT_DOUBLE_EQ(s.initial_elements.ey, 2.8e-4);
  EXPECT_DOUBLE_EQ(s.initial_elements.ix, 8.8e-4);
  EXPECT_DOUBLE_EQ(s.initial_elements.iy, -1.2e-4);
  EXPECT_DOUBLE_EQ(s.initial_elements.dL, 8.4e-5);
  EXPECT_DOUBLE_EQ(s.spacecraft.mass, 3000.0);  // Table 4.4
  EXPECT_DOUBLE_EQ(s.spacecraft.srp_area, 120.0);
  EXPECT_DOUBLE_EQ(s.spacecraft.reflectivity, 1.2);
  EXPECT_EQ(s.thrusters.name, "REF");
  ASSERT_EQ(s.thrusters.thrusters.size(), 4u);
  EXPECT_DOUBLE_EQ(s.thrusters.thrusters[0].thrust, 10.0);
  EXPECT_DOUBLE_EQ(s.thrusters.thrusters[0].min_on_time, 0.1);
  EXPECT_EQ(s.schedule.cycle_days(), 14);  // Fig. 4.3
  EXPECT_EQ(s.schedule.days_with(maneuver::DayActivity::east_west), (std::vector<int>{3, 10}));
  EXPECT_EQ(s.force_model.gravity_degree, 10);  // Table 4.2
  EXPECT_DOUBLE_EQ(s.force_model.step, 108.0);
  EXPECT_EQ(s.orbit_determination.model, sim::OrbitDeterminationModel::perfect);
}

// Replaces the first occurrence of `from` in the default text.
// `base` with the first `from` replaced by `to` (the embedded default when no base is given).
std::string edited(const std::string& from, const std::string& to,
                   std::string t = std::string(default_geo_scenario_text())) {
  const auto pos = t.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return t.replace(pos, from.size(), to);
}

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

void expect_input_error(const std::string& text, const std::string& key, const std::string& needle,
                        const std::string& message_part) {
  try {
    parse_geo_scenario(text, "bad.toml");
    FAIL() << "accepted a bad scenario (key " << key << ")";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.toml");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.line(), line_of(text, needle)) << e.what();
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
}

TEST(GeoScenario, RejectsUnknownKeysWithTheirLine) {
  const std::string t = edited("cr = 1.2", "cr = 1.2\nreflectivity = 1.3");
  expect_input_error(t, "spacecraft.reflectivity", "reflectivity = 1.3", "unknown key");
  // a unit that the reader does not know is an unknown key too
  const std::string u = edited("half_width_longitude_deg = 0.1", "half_width_longitude_arcmin = 6");
  expect_input_error(u, "slot.half_width_longitude_arcmin", "half_width_longitude_arcmin",
                     "unknown key");
  // a required key given in another unit: reported missing, with the offending key named
  const std::string r = edited("longitude_deg = 19.2", "longitude_rad = 0.335");
  expect_input_error(r, "slot.longitude_deg", "[slot]", "unknown key 'longitude_rad' on line 13");
  const std::string top = edited("name = \"geo-default\"", "name = \"x\"\nfoo = 1");
  expect_input_error(top, "foo", "foo = 1", "unknown key");
}

TEST(GeoScenario, RejectsImpossibleValuesAndWrongTypes) {
  expect_input_error(edited("mass_kg = 3000.0", "mass_kg = -3.0"), "spacecraft.mass_kg",
                     "mass_kg = -3.0", "outside");
  expect_input_error(edited("thrust_n = 10.0", "thrust_n = \"ten\""), "thrusters.thrust_n",
                     "thrust_n = \"ten\"", "must be a number");
  expect_input_error(edited("half_width_latitude_deg = 0.1", "half_width_latitude_deg = 0.0"),
                     "slot.half_width_latitude_deg", "half_width_latitude_deg = 0.0", "outside");
  expect_input_error(edited("\"NS\", \"OD\", \"EW\"", "\"NS\", \"XX\", \"EW\""),
                     "strategy.schedule", "\"XX\"", "unknown schedule day");
  expect_input_error(edited("layout = \"REF\"", "layout = \"C\""), "thrusters.layout",
                     "layout = \"C\"", "unknown thruster layout");
  expect_input_error(edited("epoch = \"2010-03-01T10:00:00\"", "epoch = \"2010-13-01T10:00:00\""),
                     "time.epoch", "epoch = \"2010-13", "epoch");
  expect_input_error(edited("gravity_order = 10", "gravity_order = 12"),
                     "force_model.gravity_order", "gravity_order = 12", "order cannot exceed");
  expect_input_error(edited("propellant_kg = 400.0", "propellant_kg = 4000.0"),
                     "spacecraft.propellant_kg", "propellant_kg = 4000.0", "below the spacecraft");
}

TEST(GeoScenario, RejectsMissingKeysAndSyntaxErrors) {
  expect_input_error(edited("mass_kg = 3000.0\n", ""), "spacecraft.mass_kg", "[spacecraft]",
                     "required key is missing");
  try {
    parse_geo_scenario(edited("[slot]", "[slot"), "bad.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line_of(std::string(default_geo_scenario_text()), "[slot]"));
    EXPECT_NE(std::string(e.what()).find("TOML syntax error"), std::string::npos);
  }
  EXPECT_THROW(read_geo_scenario("/nonexistent/scenario.toml"), InputError);
}

TEST(GeoScenario, CantedLayoutNeedsItsAngles) {
  expect_input_error(edited("layout = \"REF\"", "layout = \"canted\""), "thrusters.gamma_deg",
                     "[thrusters]", "required key is missing");
  expect_input_error(edited("layout = \"REF\"", "layout = \"REF\"\ngamma_deg = 45"),
                     "thrusters.gamma_deg", "gamma_deg = 45", "only allowed");
}

TEST(GeoScenario, ReadsACustomCovariance) {
  const std::string t = edited("model = \"perfect\"",
                               "model = \"covariance\"\ncovariance_rtn = [[1,0,0,0,0,0],[0,4,0,0,0,0],"
                               "[0,0,9,0,0,0],[0,0,0,1e-6,0,0],[0,0,0,0,1e-6,0],[0,0,0,0,0,1e-6]]");
  const sim::GeoScenario s = parse_geo_scenario(t, "ok.toml");
  EXPECT_EQ(s.orbit_determination.model, sim::OrbitDeterminationModel::covariance);
  EXPECT_DOUBLE_EQ(s.orbit_determination.covariance_rtn(2, 2), 9.0);
  const std::string bad = edited("model = \"perfect\"",
                                 "model = \"covariance\"\ncovariance_rtn = [[1,0,0,0,0,0],[0,-4,0,0,0,0],"
                                 "[0,0,9,0,0,0],[0,0,0,1e-6,0,0],[0,0,0,0,1e-6,0],[0,0,0,0,0,1e-6]]");
  expect_input_error(bad, "orbit_determination.covariance_rtn", "covariance_rtn", "positive definite");
}

std::string convex_edited(const std::string& from, const std::string& to) {
  return edited(from, to, example_text("geo-convex-a.toml"));
}

// examples/geo-convex-a.toml carries seed-002 Table 4.9 (SSA) and Table 4.8.
TEST(GeoScenario, ConvexExampleCarriesTables4_8And4_9) {
  const sim::GeoScenario s = parse_geo_scenario(example_text("geo-convex-a.toml"), "a.toml");
  EXPECT_EQ(s.planner, "convex");
  EXPECT_EQ(s.convex.mode, sim::ConvexMode::cycle);
  EXPECT_EQ(s.convex.step, 1080.0);
  EXPECT_EQ(s.convex.cer, 10);
  EXPECT_TRUE(s.convex.mean_elements);
  EXPECT_FALSE(s.convex.spp);
  EXPECT_EQ(s.convex.dl_tolerance, 4.0e-4);
  EXPECT_EQ(s.convex.final_e, sim::FinalConstraint::fixed);
  EXPECT_EQ(s.convex.final_i, sim::FinalConstraint::fixed);
  EXPECT_EQ(s.convex.final_dl, sim::FinalConstraint::window);
  EXPECT_EQ(s.convex.final_dl_tolerance, 1.0e-4);
  EXPECT_TRUE(s.convex.avoid_eclipse_firing);
  EXPECT_EQ(s.schedule.cycle_days(), 7);
  EXPECT_EQ(s.thrusters.name, "A");
  EXPECT_EQ(s.thrusters.thrusters.size(), 4u);
  EXPECT_EQ(s.errors.thrust_magnitude_sigma, 0.0167);
  EXPECT_NEAR(s.errors.thrust_direction_sigma, 0.5 * deg, 1e-15);
  EXPECT_EQ(s.errors.srp_scale_bound, 0.15);
  EXPECT_TRUE(s.initial_elements_mean);
  EXPECT_EQ(s.orbit_determination.model, sim::OrbitDeterminationModel::covariance);
  const sim::GeoScenario r = parse_geo_scenario(example_text("geo-rhc-ref.toml"), "r.toml");
  EXPECT_EQ(r.convex.mode, sim::ConvexMode::receding);
  EXPECT_EQ(r.convex.horizon, 86400.0);
  EXPECT_EQ(r.convex.replan_interval, 21600.0);
  EXPECT_EQ(r.convex.final_dl, sim::FinalConstraint::fixed);
  EXPECT_EQ(r.convex.e_tolerance, 0.05e-3);
}

TEST(GeoScenario, ConvexKeysAreChecked) {
  expect_input_error(convex_edited("mode = \"cycle\"", "mode = \"weekly\""), "strategy.convex.mode",
                     "mode = \"weekly\"", "unknown mode");
  expect_input_error(convex_edited("final_dl_tolerance_rad = 1.0e-4", "final_dl_tolerance_rad = 0.0"),
                     "strategy.convex.final_dl", "final_dl = \"window\"", "positive tolerance");
  expect_input_error(convex_edited("cer = 10", "cer = 10\ndn_min_rad_s = -1e-8"), "strategy.convex.dn_max_rad_s",
                     "[strategy.convex]", "required key is missing");
  expect_input_error(convex_edited("cer = 10", "cer = 10\ndn_min_rad_s = 1e-8\ndn_max_rad_s = -1e-8"),
                     "strategy.convex.dn_max_rad_s", "dn_max_rad_s", "must be above");
  expect_input_error(convex_edited("thrust_magnitude_sigma = 0.0167", "thrust_magnitude_sigma = -1"),
                     "errors.thrust_magnitude_sigma", "thrust_magnitude_sigma = -1", "outside");
  expect_input_error(convex_edited("step_s = 1080.0   ", "stepsize_s = 1080.0"), "strategy.convex.stepsize_s",
                     "stepsize_s", "unknown key");
  // mean initial elements are CIRS elements
  expect_input_error(edited("[initial_state]", "[initial_state]\nframe = \"EME2000\"\nelements = \"mean\""),
                     "initial_state.elements", "elements = \"mean\"", "CIRS");
}

}  // namespace
}  // namespace sk::io
