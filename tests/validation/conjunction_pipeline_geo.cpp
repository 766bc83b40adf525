// The conjunction pipeline of `stationkeep run` on examples/geo-screening.toml: the default year
// screened a week ahead of every plan against 500 synthetic GEO objects and a planted one, with the
// low-thrust position manoeuvre (PTPM, Dani 2022 §3.1) designed above the threshold. The outside
// truth is the planted object's construction (examples/conjunctions/make_geo_screening.py): at
// 2010-07-20T12:00:00 UTC it is 50 m radially above the default year's truth state, and its velocity
// is the satellite's turned about the radial axis, so the relative velocity has no radial part and
// the closest approach is exactly there, at 50 m. Checked:
//  - the first screening that sees it finds it at that TCA (1 ms) and miss (the prediction is the
//    truth's with perfect orbit determination: 0.1 m), above the 1e-4 threshold, and designs the
//    avoidance; its Pc is what `conjunction assess` computes from the CDM the run wrote for it
//    (Foster 1992, same states and covariances, 1e-9 relative);
//  - the truth's closest approach after the run is where the planner predicted the avoidance would
//    put it (1 m: planning and truth force models differ only by the SRP error, zero here), far
//    outside the hard-body radius, and the later screening finds the avoided conjunction below the
//    threshold;
//  - the year is otherwise the default year: no time outside the box, the NS and EW costs of the
//    run without the [conjunctions] section within 0.5 % (the avoidance brings the satellite back
//    onto its unmanoeuvred trajectory), and the avoidance ΔV is the sum of its burns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sk/conjunction/assess.hpp"
#include "sk/io/cdm.hpp"
#include "sk/io/results.hpp"
#include "sk/io/scenario.hpp"
#include "sk/sim/closed_loop.hpp"

namespace {

using namespace sk;

TEST(ConjunctionPipelineGeo, FindsThePlantedConjunctionAndAvoidsIt) {
  const std::string path = std::string(SK_SOURCE_DIR) + "/examples/geo-screening.toml";
  const sim::Scenario scenario = io::read_scenario(path);
  ASSERT_EQ(scenario.conjunctions->avoidance, "ptpm");
  const sim::RunResults r = sim::run(scenario);
  const Epoch planted = Epoch::from_calendar(2010, 7, 20, 12);
  const sim::SatelliteResults& sat = r.satellites.at(0);
  std::vector<std::size_t> seen;
  for (std::size_t k = 0; k < sat.conjunctions.size(); ++k) {
    const sim::ConjunctionRecord& c = sat.conjunctions[k];
    if (c.object.name == "PLANTED-DEBRIS" && std::abs(c.approach.tca - planted) < 60.0) seen.push_back(k);
  }
  ASSERT_GE(seen.size(), 2u);  // planning epochs every few days: at least two see it within their week
  const sim::ConjunctionRecord& first = sat.conjunctions[seen.front()];
  EXPECT_NEAR(first.approach.tca - planted, 0.0, 1e-3);
  EXPECT_NEAR(first.approach.miss_distance_m, 50.0, 0.1);
  EXPECT_TRUE(first.above_threshold);
  EXPECT_GT(first.pc, 1e-4);
  EXPECT_EQ(first.action.rfind("avoidance (ptpm)", 0), 0u) << first.action;
  EXPECT_GT(first.avoidance_dv, 0.0);
  // The truth after the avoidance, against the planner's prediction of it.
  EXPECT_NEAR(first.truth_miss_distance, first.predicted_miss_after, 1.0);
  EXPECT_GT(first.truth_miss_distance, 50.0 * scenario.conjunctions->hard_body_radius);
  for (std::size_t k = 1; k < seen.size(); ++k) {
    const sim::ConjunctionRecord& later = sat.conjunctions[seen[k]];
    EXPECT_FALSE(later.above_threshold) << later.screened.to_iso();
    EXPECT_LT(later.pc, scenario.conjunctions->pc_threshold);
    EXPECT_NEAR(later.approach.miss_distance_m, later.truth_miss_distance, 1.0);
  }

  // The CDM written for the first assessment, assessed as a user would.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sk-validation-conjunction-pipeline";
  std::filesystem::remove_all(dir);
  io::write_results(r, dir.string());
  char cdm_name[64];
  std::snprintf(cdm_name, sizeof cdm_name, "cdm-%04zu-2010-900A.kvn", seen.front() + 1);
  const conjunction::Cdm cdm = io::read_cdm_file((dir / cdm_name).string());
  conjunction::AssessmentOptions options;
  options.methods = {"foster"};
  const conjunction::Assessment a = conjunction::assess(cdm, options);
  EXPECT_NEAR(a.pc.at("foster"), first.pc, 1e-9 * first.pc);
  EXPECT_NEAR(a.miss_distance_m, first.approach.miss_distance_m, 1e-6);
  std::filesystem::remove_all(dir);

  // The rest of the year is the default year's.
  sim::Scenario plain = scenario;
  plain.conjunctions.reset();
  const sim::RunResults p = sim::run(plain);
  const sim::StationKeepingMetrics &m = sat.metrics, &m0 = p.satellites.at(0).metrics;
  EXPECT_EQ(m.time_outside_box, 0.0);
  EXPECT_NEAR(m.dv_ns, m0.dv_ns, 0.005 * m0.dv_ns);
  EXPECT_NEAR(m.dv_ew, m0.dv_ew, 0.005 * m0.dv_ew);
  double cam = 0.0;
  for (const auto& b : sat.burns)
    if (b.purpose == maneuver::BurnPurpose::collision_avoidance) cam += b.delta_v;
  EXPECT_NEAR(m.dv_cam, cam, 1e-9);
  EXPECT_NEAR(m.dv_cam, first.avoidance_dv, 1e-6);
  EXPECT_EQ(m0.dv_cam, 0.0);
}

// Two conjunctions whose avoidances would overlap: the planted object and an exact copy of it under
// another designation (same ephemeris, so the same encounter). One avoidance at a time (the CAM
// thruster cannot fly two profiles at once): the first is merged, the second is reported as not
// merged, and — the outside truth being that both objects fly the same trajectory — the truth
// passes both at the same, avoided, distance. The run stops 5 months in (after week 20) and the belt
// is left out, to keep the test short.
TEST(ConjunctionPipelineGeo, OverlappingAvoidancesAreMergedOneAtATime) {
  const std::string examples = std::string(SK_SOURCE_DIR) + "/examples";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sk-validation-conjunction-overlap";
  std::filesystem::create_directories(dir);
  std::string oem;
  {
    std::ifstream in(examples + "/conjunctions/planted-object.oem");
    std::ostringstream text;
    text << in.rdbuf();
    oem = text.str();
  }
  const auto replace = [](std::string t, const std::string& from, const std::string& to) {
    const auto pos = t.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return pos == std::string::npos ? t : t.replace(pos, from.size(), to);
  };
  const std::string copy = (dir / "planted-copy.oem").string();
  std::ofstream(copy) << replace(replace(oem, "OBJECT_NAME = PLANTED-DEBRIS", "OBJECT_NAME = PLANTED-COPY"),
                                 "OBJECT_ID = 2010-900A", "OBJECT_ID = 2010-901A");
  std::string text;
  {
    std::ifstream in(examples + "/geo-screening.toml");
    std::ostringstream t;
    t << in.rdbuf();
    text = t.str();
  }
  text = replace(text, "duration_days = 364", "duration_days = 150");
  text = replace(text, "catalogue = [\"conjunctions/geo-belt-500.tle\", \"conjunctions/planted-object.oem\"]",
                 "catalogue = [\"conjunctions/planted-object.oem\", \"" + copy + "\"]");
  const sim::Scenario scenario = io::parse_scenario(text, "overlap.toml", examples);
  const sim::RunResults r = sim::run(scenario);
  const sim::SatelliteResults& sat = r.satellites.at(0);
  const Epoch planted = Epoch::from_calendar(2010, 7, 20, 12);
  const sim::ConjunctionRecord *merged = nullptr, *refused = nullptr;
  std::vector<double> truth_miss;
  for (const sim::ConjunctionRecord& c : sat.conjunctions) {
    if (std::abs(c.approach.tca - planted) > 60.0) continue;
    if (c.action.rfind("avoidance (ptpm)", 0) == 0) {
      EXPECT_EQ(merged, nullptr) << "a second avoidance was merged: " << c.object.name;
      merged = &c;
    }
    if (c.action.find("would overlap") != std::string::npos) refused = &c;
    if (!std::isnan(c.truth_miss_distance)) truth_miss.push_back(c.truth_miss_distance);
  }
  ASSERT_NE(merged, nullptr);
  ASSERT_NE(refused, nullptr);
  EXPECT_NE(refused->object.name, merged->object.name);
  EXPECT_NE(refused->action.find("not merged"), std::string::npos) << refused->action;
  EXPECT_NE(refused->action.find(merged->object.name), std::string::npos) << refused->action;
  bool warned = false;
  for (const auto& w : sat.warnings) warned = warned || w.find("was not merged") != std::string::npos;
  EXPECT_TRUE(warned);
  // One design's Δv flown, and every truth miss of either object the avoided one.
  EXPECT_NEAR(sat.metrics.dv_cam, merged->avoidance_dv, 1e-6);
  ASSERT_GE(truth_miss.size(), 2u);
  for (double m : truth_miss) {
    EXPECT_NEAR(m, merged->truth_miss_distance, 1e-6);
    EXPECT_GT(m, 50.0 * scenario.conjunctions->hard_body_radius);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
