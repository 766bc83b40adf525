// The conjunction pipeline of `stationkeep run` in LEO, on examples/leo-screening.toml: mission B1
// of Cavallari 2019 under the aoc planner, its plan screened once a day three days ahead against
// 2,000 synthetic LEO element sets (SGP4) and a planted object, with the low-thrust position
// manoeuvre (PTPM, Dani 2022 §3.1) designed above the threshold. The outside truth is the planted
// object's construction (examples/conjunctions/make_planted_object.py): at 2026-03-21T06:00:00 UTC
// it is 30 m radially above examples/leo-b1.toml's truth state, on a plane turned by 30° about the
// radial axis, so the closest approach is exactly there, at 30 m, at 2·v·sin 15° ≈ 3.9 km/s.
// Checked:
//  - the first screening that sees it (at most three days before) finds it at that TCA (1 ms) and
//    miss (0.1 m: perfect orbit determination, no aoc burn between that screening and TCA in the
//    leo-b1 truth, planning and truth force models equal), above the 1e-4 threshold, and merges the
//    avoidance; the CDM the run wrote for it gives the same Pc in `conjunction assess` (Foster
//    1992, 1e-9 relative);
//  - the truth's closest approach is where the planner predicted the avoidance would put it (1 m)
//    and the later screenings find it below the threshold at the truth's miss (1 m);
//  - the aoc planner's station keeping is the run's without [conjunctions] (PTPM brings the
//    satellite back onto its unmanoeuvred trajectory): NS and EW ΔV within 0.5 %, in-track and
//    cross-track time inside S1 and S within one node; the avoidance ΔV is the sum of its burns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "sk/conjunction/assess.hpp"
#include "sk/io/cdm.hpp"
#include "sk/io/results.hpp"
#include "sk/io/scenario.hpp"
#include "sk/sim/closed_loop.hpp"

namespace {

using namespace sk;

TEST(ConjunctionPipelineLeo, FindsThePlantedConjunctionAndAvoidsItUnderTheAoc) {
  const sim::Scenario scenario = io::read_scenario(std::string(SK_SOURCE_DIR) + "/examples/leo-screening.toml");
  ASSERT_TRUE(scenario.conjunctions.has_value());
  EXPECT_EQ(scenario.conjunctions->avoidance, "ptpm");
  EXPECT_EQ(scenario.conjunctions->catalogue.size(), 2001u);
  const sim::RunResults r = sim::run(scenario);
  const Epoch planted = Epoch::from_calendar(2026, 3, 21, 6);
  const sim::SatelliteResults& sat = r.satellites.at(0);
  std::vector<std::size_t> seen;
  for (std::size_t k = 0; k < sat.conjunctions.size(); ++k) {
    const sim::ConjunctionRecord& c = sat.conjunctions[k];
    if (c.object.name == "PLANTED-LEO-DEBRIS" && std::abs(c.approach.tca - planted) < 60.0) seen.push_back(k);
  }
  ASSERT_GE(seen.size(), 2u);  // screened daily, three days ahead
  const sim::ConjunctionRecord& first = sat.conjunctions[seen.front()];
  EXPECT_LE(planted - first.screened, scenario.conjunctions->look_ahead);
  EXPECT_NEAR(first.approach.tca - planted, 0.0, 1e-3);
  EXPECT_NEAR(first.approach.miss_distance_m, 30.0, 0.1);
  EXPECT_NEAR(first.approach.relative_speed_mps, 2.0 * first.approach.primary_state.tail<3>().norm() * std::sin(15.0 * M_PI / 180.0),
              1.0);
  EXPECT_TRUE(first.above_threshold);
  EXPECT_EQ(first.action.rfind("avoidance (ptpm)", 0), 0u) << first.action;
  EXPECT_NEAR(first.truth_miss_distance, first.predicted_miss_after, 1.0);
  EXPECT_GT(first.truth_miss_distance, 10.0 * scenario.conjunctions->hard_body_radius);
  for (std::size_t k = 1; k < seen.size(); ++k) {
    const sim::ConjunctionRecord& later = sat.conjunctions[seen[k]];
    EXPECT_FALSE(later.above_threshold) << later.screened.to_iso();
    EXPECT_NEAR(later.approach.miss_distance_m, later.truth_miss_distance, 1.0);
  }
  // Screened once a day: consecutive screenings of the object a day apart (to the node spacing).
  for (std::size_t k = 1; k < seen.size(); ++k)
    EXPECT_NEAR(sat.conjunctions[seen[k]].screened - sat.conjunctions[seen[k - 1]].screened, 86400.0, 6100.0);

  // The CDM written for the first assessment, assessed as a user would.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sk-validation-conjunction-pipeline-leo";
  std::filesystem::remove_all(dir);
  io::write_results(r, dir.string());
  char cdm_name[64];
  std::snprintf(cdm_name, sizeof cdm_name, "cdm-%04zu-2026-900A.kvn", seen.front() + 1);
  const conjunction::Cdm cdm = io::read_cdm_file((dir / cdm_name).string());
  conjunction::AssessmentOptions options;
  options.methods = {"foster"};
  const conjunction::Assessment a = conjunction::assess(cdm, options);
  EXPECT_NEAR(a.pc.at("foster"), first.pc, 1e-9 * first.pc);
  std::filesystem::remove_all(dir);

  // The aoc planner's station keeping is the run's without the pipeline.
  sim::Scenario plain = scenario;
  plain.conjunctions.reset();
  const sim::RunResults p = sim::run(plain);
  const sim::SatelliteResults& s0 = p.satellites.at(0);
  EXPECT_NEAR(sat.metrics.dv_ns, s0.metrics.dv_ns, 0.005 * s0.metrics.dv_ns);
  EXPECT_NEAR(sat.metrics.dv_ew, s0.metrics.dv_ew, 0.005 * s0.metrics.dv_ew);
  ASSERT_TRUE(sat.leo && s0.leo);
  EXPECT_EQ(sat.leo->nodes, s0.leo->nodes);
  EXPECT_NEAR(sat.leo->inside_s1, s0.leo->inside_s1, 1);
  EXPECT_NEAR(sat.leo->inside_s, s0.leo->inside_s, 1);
  double cam = 0.0;
  for (const auto& b : sat.burns)
    if (b.purpose == maneuver::BurnPurpose::collision_avoidance) cam += b.delta_v;
  EXPECT_NEAR(sat.metrics.dv_cam, cam, 1e-9);
  EXPECT_NEAR(sat.metrics.dv_cam, first.avoidance_dv, 1e-6);
  EXPECT_EQ(s0.metrics.dv_cam, 0.0);
}

}  // namespace
