// The conjunction pipeline of `stationkeep run` on examples/geo-screening.toml: the default year
// screened a week ahead of every plan against 500 synthetic GEO objects and a planted one. The
// outside truth is the planted object's construction (examples/conjunctions/make_geo_screening.py):
// at 2010-07-20T12:00:00 UTC it is 50 m radially above the default year's truth state, and its
// velocity is the satellite's turned about the radial axis, so the relative velocity has no radial
// part and the closest approach is exactly there, at 50 m. Checked:
//  - the pipeline finds it from every planning epoch whose week holds the TCA, at that TCA (1 ms)
//    and miss (the prediction is the truth's with perfect orbit determination: 0.1 m);
//  - the truth's closest approach found after the run is the constructed one (1 mm, 1 ms);
//  - its Pc is above the 1e-4 threshold and is what `conjunction assess` computes from the CDM the
//    run wrote for it (Foster 1992, same states and covariances, 1e-9 relative);
//  - without the [conjunctions] section the year is the same to the bit (screening changes nothing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "sk/conjunction/assess.hpp"
#include "sk/io/cdm.hpp"
#include "sk/io/results.hpp"
#include "sk/io/scenario.hpp"
#include "sk/sim/closed_loop.hpp"

namespace {

using namespace sk;

TEST(ConjunctionPipelineGeo, FindsThePlantedConjunctionAndItsTruth) {
  const std::string path = std::string(SK_SOURCE_DIR) + "/examples/geo-screening.toml";
  const sim::Scenario scenario = io::read_scenario(path);
  const sim::RunResults r = sim::run(scenario);
  const Epoch planted = Epoch::from_calendar(2010, 7, 20, 12);
  const sim::SatelliteResults& sat = r.satellites.at(0);
  int found = 0;
  std::size_t last = 0;
  for (std::size_t k = 0; k < sat.conjunctions.size(); ++k) {
    const sim::ConjunctionRecord& c = sat.conjunctions[k];
    if (c.object.name != "PLANTED-DEBRIS" || std::abs(c.approach.tca - planted) > 60.0) continue;
    ++found;
    last = k;
    EXPECT_NEAR(c.approach.tca - planted, 0.0, 1e-3) << c.screened.to_iso();
    EXPECT_NEAR(c.approach.miss_distance_m, 50.0, 0.1) << c.screened.to_iso();
    EXPECT_TRUE(c.above_threshold);
    EXPECT_GT(c.pc, 1e-4);
    EXPECT_NEAR(c.truth_miss_distance, 50.0, 1e-3);
    EXPECT_NEAR(c.truth_tca - planted, 0.0, 1e-3);
  }
  // Planning epochs every few days: at least two see the TCA within their week.
  EXPECT_GE(found, 2);

  // The CDM written for the last assessment, assessed as a user would.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sk-validation-conjunction-pipeline";
  std::filesystem::remove_all(dir);
  io::write_results(r, dir.string());
  char cdm_name[64];
  std::snprintf(cdm_name, sizeof cdm_name, "cdm-%04zu-2010-900A.kvn", last + 1);
  const conjunction::Cdm cdm = io::read_cdm_file((dir / cdm_name).string());
  conjunction::AssessmentOptions options;
  options.methods = {"foster"};
  const conjunction::Assessment a = conjunction::assess(cdm, options);
  EXPECT_NEAR(a.pc.at("foster"), sat.conjunctions[last].pc, 1e-9 * sat.conjunctions[last].pc);
  EXPECT_NEAR(a.miss_distance_m, sat.conjunctions[last].approach.miss_distance_m, 1e-6);
  std::filesystem::remove_all(dir);

  // Screening observes; it does not act (no avoidance yet): the same year without it.
  sim::Scenario plain = scenario;
  plain.conjunctions.reset();
  const sim::RunResults p = sim::run(plain);
  EXPECT_EQ(p.satellites.at(0).metrics.dv_total, sat.metrics.dv_total);
  EXPECT_EQ(p.satellites.at(0).ephemeris.back().state_gcrf, sat.ephemeris.back().state_gcrf);
}

}  // namespace
