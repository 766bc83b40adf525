// stationkeep propagate SCENARIO.toml [--output DIR]: propagates the scenario's satellites ballistically
// (planners are not run) with the scenario's force model and integrator, and writes
// DIR/ephemeris.oem (CCSDS OEM, GCRF, UTC, one segment per satellite) and DIR/longitude_latitude.csv
// (satellite, epoch, Earth-fixed longitude and geocentric latitude in ITRF with the scenario's EOP,
// radius). The two files appear together or not at all (sk/io/results_directory.hpp); the output
// location and the span of every input are checked before the propagation starts.
// With --tle FILE (or --omm FILE, a CCSDS OMM) the initial state of the scenario's satellite is
// replaced by the SGP4 state of the element set at the scenario epoch (TEME → GCRF with the
// scenario's EOP; Vallado et al. 2006), which the scenario's force model then propagates.
#include <fmt/core.h>
#include <fmt/os.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <variant>

#include "apps/commands.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/io/oem.hpp"
#include "sk/io/results_directory.hpp"
#include "sk/io/scenario.hpp"
#include "sk/io/omm.hpp"
#include "sk/io/tle.hpp"
#include "sk/propagate/sgp4.hpp"
#include "sk/io/catalogue.hpp"
#include "sk/sim/ballistic.hpp"
#include "sk/sim/force_model.hpp"
#include "sk/sim/initial_state.hpp"
#include "sk/propagate/propagator.hpp"

namespace sk::app {

namespace {

struct PropagateOptions {
  std::string scenario;
  std::string output;  // empty: out/<scenario name>
  std::string tle;     // a TLE file whose set gives the initial state (empty: the scenario's)
  std::string omm;     // or a CCSDS OMM file (KVN or XML) with SGP4 mean elements
  int tle_object = -1; // catalogue number of the set to use when the file holds several
};

std::string longitude_latitude_csv(const sim::ForceModelEnvironment& env, const std::vector<sim::BallisticTrajectory>& all) {
  std::string csv = "satellite,epoch,longitude_deg,latitude_deg,radius_m\n";
  for (const auto& p : all)
    for (const auto& s : p.result.samples) {
      const sim::EarthFixedPosition e = sim::earth_fixed_position(env, s.epoch, s.state.head<3>());
      csv += fmt::format("{},{},{:.9f},{:.9f},{:.4f}\n", p.name, s.epoch.to_iso(TimeScale::UTC, 3), e.longitude_deg,
                         e.latitude_deg, e.radius_m);
    }
  return csv;
}

void run_propagate(const PropagateOptions& o) {
  const auto wall0 = std::chrono::steady_clock::now();
  const sim::Scenario scenario = io::read_scenario(o.scenario);
  const sim::ForceModelEnvironment env =
      sim::build_force_model(scenario.force_model, scenario.source, scenario.epoch, scenario.end());
  std::optional<propagate::Sgp4> sgp4;
  if (!o.tle.empty() && !o.omm.empty()) throw InputError("give --tle or --omm, not both");
  if (!o.tle.empty() || !o.omm.empty()) {
    if (scenario.satellites.size() != 1)
      throw InputError(o.tle.empty() ? o.omm : o.tle, 0, "", fmt::format("--tle/--omm set the initial state of one satellite; the scenario has {}",
                                                  scenario.satellites.size()));
    sgp4.emplace(io::read_element_set(o.tle.empty() ? o.omm : o.tle, o.tle.empty(), o.tle_object, "--tle-object"));
  }
  io::ResultsDirectory out(o.output.empty() ? "out/" + scenario.name : o.output);
  out.prepare();  // an unwritable or unsuitable output location fails here, before the work
  const auto wall1 = std::chrono::steady_clock::now();
  for (const auto& sat : scenario.satellites)
    if (!std::holds_alternative<sim::NoPlanner>(sat.planner))
      fmt::print("note: {}: propagate is ballistic, its {} planner is not run\n", sat.name, sim::planner_name(sat.planner));
  if (sgp4) {
    const double days = (scenario.epoch - sgp4->epoch()) / 86400.0;
    fmt::print("initial state   {} of object {} (epoch {} UTC) by SGP4, {:.3f} d after its epoch\n",
               o.tle.empty() ? "OMM" : "TLE", sgp4->elements().catalog_number, sgp4->epoch().to_iso(TimeScale::UTC, 3), days);
    if (std::abs(days) > 30)
      fmt::print("note: SGP4 states drift from the truth by kilometres per day away from the element epoch\n");
  }
  const std::vector<sim::BallisticTrajectory> all = sim::propagate_ballistic(scenario, env, sgp4 ? &*sgp4 : nullptr);
  const auto wall2 = std::chrono::steady_clock::now();

  io::Oem oem;
  for (const auto& p : all) {
    io::OemSegment seg;
    seg.metadata.object_name = p.name;
    seg.metadata.object_id = p.object_id;
    seg.metadata.center_name = "EARTH";
    seg.metadata.ref_frame = "GCRF";
    seg.metadata.time_system = "UTC";
    seg.metadata.start_time = p.result.samples.front().epoch;
    seg.metadata.stop_time = p.result.samples.back().epoch;
    seg.comments.push_back("stationkeep propagate " + std::filesystem::path(o.scenario).filename().string());
    for (const auto& s : p.result.samples) seg.states.push_back({s.epoch, s.state, std::nullopt});
    oem.segments.push_back(std::move(seg));
  }
  // Both texts are made first (the CSV needs EOP at every sample), then written and committed.
  const std::string oem_text = io::format_oem(oem);
  const std::string csv_text = longitude_latitude_csv(env, all);
  out.write_file("ephemeris.oem", oem_text);
  out.write_file("longitude_latitude.csv", csv_text);
  out.commit();
  const std::string oem_path = (out.target() / "ephemeris.oem").string();
  const std::string csv_path = (out.target() / "longitude_latitude.csv").string();

  fmt::print("scenario        {}\n", scenario.name);
  for (const auto& p : all) {
    const auto& f = p.result.final_state;
    const sim::EarthFixedPosition e = sim::earth_fixed_position(env, f.epoch, f.state.head<3>());
    fmt::print("satellite       {}\n", p.name);
    fmt::print("final epoch     {} UTC\n", f.epoch.to_iso(TimeScale::UTC, 3));
    fmt::print("final GCRF r    {:.3f} {:.3f} {:.3f} m\n", f.state[0], f.state[1], f.state[2]);
    fmt::print("final GCRF v    {:.6f} {:.6f} {:.6f} m/s\n", f.state[3], f.state[4], f.state[5]);
    fmt::print("final longitude {:.6f} deg\n", e.longitude_deg);
    fmt::print("final latitude  {:.6f} deg\n", e.latitude_deg);
    fmt::print("steps {}  evaluations {}\n", p.result.steps, p.result.evaluations);
  }
  fmt::print("setup {:.3f} s  propagation {:.3f} s\n", std::chrono::duration<double>(wall1 - wall0).count(),
             std::chrono::duration<double>(wall2 - wall1).count());
  fmt::print("wrote {} and {}\n", oem_path, csv_path);
}

}  // namespace

void register_propagate(CLI::App& app) {
  auto options = std::make_shared<PropagateOptions>();
  auto* sub = app.add_subcommand("propagate", "propagate a scenario's spacecraft; writes an OEM and a longitude/latitude CSV");
  sub->add_option("scenario", options->scenario, "scenario TOML file")->required();
  sub->add_option("--output,-o", options->output,
                  "output directory, replaced whole by the new results (default: out/<scenario name>)");
  sub->add_option("--tle", options->tle,
                  "TLE file (two- or three-line sets): its set's SGP4 state at the scenario epoch replaces the "
                  "satellite's initial state");
  sub->add_option("--omm", options->omm,
                  "CCSDS OMM file (KVN or XML) with SGP4 mean elements, used as --tle is");
  sub->add_option("--tle-object", options->tle_object, "catalogue number of the set to use from the --tle or --omm file");
  sub->callback([options] { run_propagate(*options); });
}

}  // namespace sk::app
