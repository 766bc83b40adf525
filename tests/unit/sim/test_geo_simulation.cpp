// Closed-loop simulator. Truths: (1) in a two-body world the planner's prediction is exact, so the
// executed finite burns must meet the planner's targets (i = 0 at the end of the NS day; ΔL = 0
// and e = 0 with a zero SPP radius at the end of the EW cycle) up to the finite-burn realisation
// loss of seed-002 eq. (4.56) and second-order terms; (2) a seeded OD error model is reproducible
// bit for bit and changes with the seed; (3) the result files follow DESIGN.md §7.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/io/geo_scenario.hpp"
#include "sk/io/oem.hpp"
#include "sk/io/results.hpp"
#include "sk/sim/geo_simulation.hpp"

namespace sk::sim {
namespace {

const sim::TimelineSample& sample_at(const SimulationResults& r, double days) {
  for (const auto& t : r.timeline)
    if (std::abs((t.epoch - r.start) - days * 86400.0) < 1.0) return t;
  throw Error("no timeline sample at day " + std::to_string(days));
}

TEST(GeoSimulation, TwoBodyRunMeetsThePlannerTargets) {
  GeoScenario s = io::default_geo_scenario();
  s.duration = 14.0 * 86400.0;
  s.force_model.gravity_degree = 0;
  s.force_model.gravity_order = 0;
  s.force_model.sun = s.force_model.moon = s.force_model.srp = false;
  s.conventional.spp_radius = 0.0;
  const SimulationResults r = run_simulation(s);
  ASSERT_EQ(r.metrics.firings_ns, 1);
  ASSERT_EQ(r.metrics.firings_ew, 4);

  // The planner's model is linear with B at the slot centre (eq. 2.11): the true longitude differs
  // from α by |ΔL| + 2e ≤ 6.7e-4 rad and r/a from 1 by e ≤ 3e-4, and the finite 820 s NS burn loses
  // Δα²/24 = 1.5e-4 (eq. 4.56): together a relative error ≤ 1.1e-3 of the 0.89 mrad correction,
  // 1e-6 rad.
  const auto& after_ns = sample_at(r, 2.0);
  EXPECT_LT(std::hypot(after_ns.elements.ix, after_ns.elements.iy), 1e-6);
  EXPECT_GT(std::hypot(r.timeline.front().elements.ix, r.timeline.front().elements.iy), 8e-4);

  // EW target at day 4 + 7 days = day 10 (before the day-11 burns). The same ~1e-3 linear-model
  // error on the 2.9e-4 e correction (3e-7) plus the NS burn's coupling into e through the
  // tan(i/2) u_n terms of eq. (2.7), (i/2)·Δv/V = 4e-7: tolerance 1e-6. ΔL integrates a 1e-3
  // relative error of the impulses' Δn (~1e-8 rad/s) over 6 days: 5e-6 rad (210 m along track).
  const auto& target = sample_at(r, 10.0);
  EXPECT_LT(std::hypot(target.elements.ex, target.elements.ey), 1e-6);
  EXPECT_LT(std::abs(target.elements.dL), 5e-6);
  EXPECT_GT(std::hypot(r.timeline.front().elements.ex, r.timeline.front().elements.ey), 2.5e-4);
}

TEST(GeoSimulation, SeededOrbitDeterminationErrorsAreReproducible) {
  GeoScenario s = io::default_geo_scenario();
  s.duration = 6.0 * 86400.0;
  s.orbit_determination.model = OrbitDeterminationModel::covariance;
  RunOptions options;
  options.seed = 7;
  const SimulationResults a = run_simulation(s, options);
  const SimulationResults b = run_simulation(s, options);
  options.seed = 8;
  const SimulationResults c = run_simulation(s, options);
  ASSERT_EQ(a.burns.size(), b.burns.size());
  ASSERT_EQ(a.burns.size(), c.burns.size());
  for (std::size_t k = 0; k < a.burns.size(); ++k) {
    EXPECT_EQ(a.burns[k].delta_v, b.burns[k].delta_v);  // bit for bit
    EXPECT_EQ(a.burns[k].start, b.burns[k].start);
  }
  EXPECT_NE(a.burns.back().delta_v, c.burns.back().delta_v);
}

TEST(GeoSimulation, RejectsASchedulesWithoutLeadingOdDay) {
  GeoScenario s = io::default_geo_scenario();
  s.schedule.days[0] = maneuver::DayActivity::north_south;
  EXPECT_THROW(run_simulation(s), InputError);
}

TEST(GeoSimulation, WritesTheResultsContract) {
  GeoScenario s = io::default_geo_scenario();
  s.duration = 5.0 * 86400.0;
  const SimulationResults r = run_simulation(s);
  const auto dir = std::filesystem::temp_directory_path() / "sk_geo_results_test";
  std::filesystem::remove_all(dir);
  io::write_results(r, dir.string());
  std::ifstream js(dir / "summary.json");
  const auto j = nlohmann::json::parse(js);
  const auto& sat = j.at("satellites").at(0);
  for (const char* key : {"dv_total_mps", "dv_ns_mps", "dv_ew_mps", "firings_total", "firings_ns",
                          "firings_ew", "propellant_kg", "max_abs_lon_dev_deg", "max_abs_lat_deg",
                          "time_outside_box_s"})
    EXPECT_TRUE(sat.contains(key)) << key;
  EXPECT_EQ(sat.at("firings_total").get<int>(), static_cast<int>(r.burns.size()));
  EXPECT_EQ(j.at("scenario").get<std::string>(), "geo-default");
  EXPECT_TRUE(j.contains("wall_time_s"));
  // dv_total = ns + ew; propellant = F t / (Isp g0) summed
  EXPECT_NEAR(sat.at("dv_total_mps").get<double>(),
              sat.at("dv_ns_mps").get<double>() + sat.at("dv_ew_mps").get<double>(), 1e-12);
  double propellant = 0.0;
  for (const auto& b : r.burns) propellant += b.thrust * b.duration / (290.0 * constants::standard_gravity);
  EXPECT_NEAR(sat.at("propellant_kg").get<double>(), propellant, 1e-9);

  auto lines = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) ++n;
    return n;
  };
  EXPECT_EQ(lines(dir / "maneuvers.csv"), 1 + static_cast<int>(r.burns.size()));
  EXPECT_EQ(lines(dir / "timeline.csv"), 1 + static_cast<int>(r.timeline.size()));
  EXPECT_EQ(static_cast<int>(r.timeline.size()), 5 * 24 + 1);  // hourly, both ends
  // The OEM reads back through the project's CCSDS reader with every truth sample.
  const io::Oem oem = io::read_oem((dir / "ephemeris.oem").string());
  ASSERT_EQ(oem.segments.size(), 1u);
  ASSERT_EQ(oem.segments[0].states.size(), r.ephemeris.size());
  EXPECT_EQ(oem.segments[0].metadata.ref_frame, "GCRF");
  // km with the writer's decimals: 1 mm is ample
  EXPECT_LT((oem.segments[0].states[0].state.head<3>() - r.ephemeris[0].state_gcrf.head<3>()).norm(), 1e-3);
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json.tmp"));
  const std::string table = io::summary_table(r);
  EXPECT_NE(table.find("north-south"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sk::sim
