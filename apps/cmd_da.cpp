// stationkeep da export-law SCENARIO: writes the order-k correction map of one energy-optimal thrust
// arc of the DA planner (Carcano 2022 §3.3.2, eq. 3.15) as a standalone C99 source file — the
// initial costates λ0 as a polynomial of the start and target deviations, to evaluate on board as a
// feedback law (sk/geo/da_c_law.hpp). The map is built in the planner's model (the scenario's
// spacecraft and [strategy.da] keys, anchored at the scenario epoch) about the slot's nominal
// geostationary state at the arc's start. (issue #13, added by dalaw)
#include <fmt/core.h>

#include <fstream>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "sk/core/error.hpp"
#include "sk/geo/da_c_law.hpp"
#include "sk/geo/da_eop_map.hpp"
#include "sk/geo/da_planner.hpp"
#include "sk/io/scenario.hpp"

namespace sk::app {
namespace {

struct ExportLawArguments {
  std::string scenario_file;
  std::string output;
  std::string order = "2";
  std::string day = "0";
  std::string function_name = "sk_da_costate_law";
};

void export_law(const ExportLawArguments& args) {
  const sim::Scenario scenario = io::read_scenario(args.scenario_file);
  const int order = static_cast<int>(parse_count(args.order, "--order", 1, 6));
  const double day = static_cast<double>(parse_count(args.day, "--day", 0, 100000));
  if (scenario.satellites.empty()) throw InputError(args.scenario_file, 0, "satellite", "the scenario has no satellite");
  const sim::SatelliteScenario& sat = scenario.satellites.front();
  const auto* da = std::get_if<geo::DaSettings>(&sat.planner);
  if (!da) throw InputError(args.scenario_file, 0, "strategy.planner", "export-law needs planner = \"da\"");
  if (!sat.slot) throw InputError(args.scenario_file, 0, "slot", "export-law needs the satellite's slot");
  if (sat.thrusters.thrusters.empty())
    throw InputError(args.scenario_file, 0, "thrusters", "export-law needs a thruster (its I_sp)");
  if (!(day * 86400.0 < scenario.duration))
    throw InputError("", 0, "--day", "must fall inside the scenario's duration");
  // The planner's model (as sk/sim/planners.cpp builds it for planner = "da").
  geo::SeedModelParameters p;
  p.reflectivity = sat.spacecraft.reflectivity;
  p.area = sat.spacecraft.srp_area;
  p.mass = sat.spacecraft.mass;
  p.third_body_degree = da->third_body_degree;
  if (da->force_model_gm) p.gm = constants::gm_earth;
  const geo::SeedModel m = geo::make_seed_model_on_project_frames(p, scenario.epoch);
  const geo::Slot& slot = scenario.slots[*sat.slot].slot;
  const Vec6d reference = geo::nominal_slot_state(m, slot.longitude, m.length_unit());
  geo::EopSettings es;
  es.arc_step = da->arc_step;
  es.specific_impulse = sat.thrusters.thrusters.front().isp;
  es.g0 = da->g0;
  const double t0 = day * 86400.0 / m.time_unit();
  const geo::EopMap map = geo::build_eop_map(m, t0, da->arc_duration, reference, order, es);
  geo::CLawOptions options;
  options.function_name = args.function_name;
  options.description = fmt::format(
      "Scenario {} ({}): the arc of {} h starting {} days after the epoch, expanded about the\n"
      "slot's nominal geostationary state at {:.6f} deg east.",
      scenario.name, args.scenario_file, da->arc_duration / 3600.0, day, slot.longitude / constants::deg);
  const std::string source = geo::eop_map_c_source(map, m, options);
  std::ofstream out(args.output, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(args.output, 0, "--output", "cannot be written");
  out << source;
  out.close();
  if (!out) throw InputError(args.output, 0, "--output", "cannot be written");
  fmt::print("order-{} feedback law ({} bytes of C99) written to {}\n", order, source.size(), args.output);
}

}  // namespace

void register_da(CLI::App& app) {
  auto* sub = app.add_subcommand("da", "Tools of the DA planner (Carcano 2022)");
  sub->require_subcommand(1);
  auto args = std::make_shared<ExportLawArguments>();
  auto* law = sub->add_subcommand(
      "export-law",
      "Write the order-k correction map of one thrust arc (the initial costates as a polynomial of the start and "
      "target deviations, Carcano 2022 §3.3.2 eq. 3.15) as a standalone C99 source file to fly as a feedback law");
  law->add_option("scenario", args->scenario_file, "Scenario file (TOML) with planner = \"da\"")
      ->required()
      ->check(CLI::ExistingFile);
  law->add_option("-o,--output", args->output, "The C source file to write")->required();
  law->add_option("--order", args->order, "Order of the map, 1 to 6 (Carcano 2022 uses 1 to 3)")->capture_default_str();
  law->add_option("--day", args->day, "The arc starts this many whole days after the scenario epoch")
      ->capture_default_str();
  law->add_option("--function", args->function_name, "Name of the generated C function")->capture_default_str();
  law->callback([args] { export_law(*args); });
}

}  // namespace sk::app
