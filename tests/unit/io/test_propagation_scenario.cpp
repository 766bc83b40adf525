// Propagation scenario files: the shipped example parses with its paths resolved against the file,
// the at-rest GEO initial state is at rest in ITRF, and bad input is rejected with file, line, key.
#include <gtest/gtest.h>

#include <filesystem>

#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/io/propagation_scenario.hpp"

namespace {

using namespace sk;

const std::string example = std::string(SK_SOURCE_DIR) + "/examples/geo-drift-2003.toml";

TEST(PropagationScenario, TheGeoDrift2003ExampleParsesAndItsDataPathsExist) {
  const io::PropagationScenario s = io::read_propagation_scenario(example);
  EXPECT_EQ(s.name, "geo-drift-2003");
  EXPECT_EQ(s.epoch, Epoch::from_calendar(2003, 1, 1));
  EXPECT_DOUBLE_EQ(s.duration, 365 * 86400.0);
  EXPECT_DOUBLE_EQ(s.spacecraft.mass, 3000.0);
  EXPECT_DOUBLE_EQ(s.spacecraft.srp_area, 120.0);
  EXPECT_DOUBLE_EQ(s.spacecraft.cr, 1.2);
  EXPECT_EQ(s.force_model.gravity_degree, 10);
  EXPECT_TRUE(std::filesystem::exists(s.force_model.gravity)) << s.force_model.gravity;
  EXPECT_TRUE(std::filesystem::exists(s.force_model.ephemeris)) << s.force_model.ephemeris;
  ASSERT_EQ(s.force_model.eop_files.size(), 2u);
  for (const auto& f : s.force_model.eop_files) EXPECT_TRUE(std::filesystem::exists(f)) << f;
  EXPECT_DOUBLE_EQ(s.output.step, 3600.0);
}

TEST(PropagationScenario, GeostationaryAtRestIsAtRestInItrfAtTheSynchronousRadius) {
  const io::PropagationScenario s = io::read_propagation_scenario(example);
  const io::PropagationSetup setup = io::build_propagation(s);
  const Vec6d itrf = transform_state(setup.request.initial_state, Frame::GCRF, Frame::ITRF, s.epoch,
                                     io::eop_at(setup, s.epoch));
  // Truth: the definition (GM/ω²)^(1/3), GM of EGM96 = 3.986004415e14, ω = 7.292115e-5 rad/s.
  const double radius = std::cbrt(3.986004415e14 / (7.292115e-5 * 7.292115e-5));
  EXPECT_NEAR(itrf.head<3>().norm(), radius, 1e-6);
  EXPECT_NEAR(std::atan2(itrf[1], itrf[0]) / constants::deg, 19.2, 1e-12);
  EXPECT_NEAR(itrf[2], 0.0, 1e-6);
  EXPECT_LT(itrf.tail<3>().norm(), 1e-9);  // round trip of the frame transformation only
}

struct Failure {
  int line = -1;
  std::string key;
};

Failure parse_failure(const std::string& text) {
  try {
    io::parse_propagation_scenario(text, "test.toml", "");
  } catch (const InputError& e) {
    return {e.line(), e.key()};
  }
  return {};
}

const char* valid = R"(name = "t"
[time]
epoch = "2003-01-01T00:00:00"
duration_days = 1
[spacecraft]
mass_kg = 1000
[initial_state]
position_km = [42164, 0, 0]
velocity_kmps = [0, 3.07, 0]
)";

TEST(PropagationScenario, RejectsUnknownKeysWrongTypesAndImpossibleValuesWithLineAndKey) {
  EXPECT_EQ(parse_failure(valid).line, -1);  // the base text is accepted
  Failure f = parse_failure(std::string(valid) + "[force_model]\ngravity_degre = 4\n");
  EXPECT_EQ(f.line, 11);
  EXPECT_EQ(f.key, "force_model.gravity_degre");
  f = parse_failure(std::string(valid) + "[force_model]\nsun = \"yes\"\n");
  EXPECT_EQ(f.line, 11);
  EXPECT_EQ(f.key, "force_model.sun");
  std::string negative_mass = valid;
  negative_mass.replace(negative_mass.find("mass_kg = 1000"), 14, "mass_kg = -5.0");
  f = parse_failure(negative_mass);
  EXPECT_EQ(f.line, 6);
  EXPECT_EQ(f.key, "spacecraft.mass_kg");
  f = parse_failure(std::string(valid) + "[integrator]\nmethod = \"rk4\"\n");
  EXPECT_EQ(f.key, "integrator.step_s");  // RK4 needs its step
  f = parse_failure(std::string(valid) + "[force_model]\nshadow = \"umbral\"\n");
  EXPECT_EQ(f.line, 11);
  EXPECT_EQ(f.key, "force_model.shadow");
  std::string inside = valid;
  inside.replace(inside.find("[42164, 0, 0]"), 13, "[5000, 0, 0]");
  f = parse_failure(inside);
  EXPECT_EQ(f.line, 8);
  EXPECT_EQ(f.key, "initial_state.position_km");
}

}  // namespace
