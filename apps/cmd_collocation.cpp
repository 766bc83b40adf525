// stationkeep collocation design FILE: checks a collocation window design against the constraints
// of de Bruijn 2017 Table 3.1 (C1 slot budget (3.75), C2 radial–normal safety distance over the
// windows (Problem 3.1), C3/C4 sensor-cone open ends (Problem 3.4)) and prints each margin
// (sk/collocation/design_check.hpp, file format in sk/io/collocation_design.hpp).
#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "sk/collocation/rational_maps.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/io/collocation_design.hpp"

namespace sk::app {

namespace {

// FIRST:LAST:STEP for `option`, each value within [lo, hi], at most 2001 values.
collocation::GridAxis parse_axis(const std::string& text, const char* option, double lo, double hi, double scale) {
  const std::string what = fmt::format("option {} '{}': expected FIRST:LAST:STEP with {:g} <= FIRST < LAST <= {:g}, STEP > 0, "
                                       "at most 2001 values", option, text, lo, hi);
  double v[3];
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t end = k < 2 ? text.find(':', start) : text.size();
    if (end == std::string::npos) throw InputError(what);
    const std::string part = text.substr(start, end - start);
    std::size_t used = 0;
    try {
      v[k] = std::stod(part, &used);
    } catch (const std::exception&) {
      throw InputError(what);
    }
    if (used != part.size() || part.empty() || !std::isfinite(v[k])) throw InputError(what);
    start = end + 1;
  }
  if (!(v[0] >= lo) || !(v[1] <= hi) || !(v[1] > v[0]) || !(v[2] > 0.0) || (v[1] - v[0]) / v[2] > 2000.0)
    throw InputError(what);
  return {v[0] * scale, v[1] * scale, v[2] * scale};
}

double parse_phi_a(const std::string& text) {
  const std::string what = "option --phi-a '" + text + "': expected a number in [0, 2]";
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw InputError(what);
  }
  if (used != text.size() || !std::isfinite(v) || v < 0.0 || v > 2.0) throw InputError(what);
  return v;
}

}  // namespace

void register_collocation(CLI::App& app) {
  auto* sub = app.add_subcommand("collocation", "Collocation of GEO fleets (de Bruijn 2017 ch. 3)");
  sub->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto* design = sub->add_subcommand(
      "design",
      "Check a window design against de Bruijn 2017 Table 3.1 (slot, 5 km radial–normal distance, sensor "
      "cones) and print the margins; exit code 4 when a constraint is not met");
  design->add_option("design_file", *file, "Design file (TOML; examples/collocation-option-1.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  design->callback([file] {
    const collocation::CollocationDesign d = io::read_collocation_design(*file);
    const auto checks = collocation::check_design(d);
    fmt::print("Collocation design {}: leader and {} follower(s), |φ_a| ≤ {:g}\n", *file, d.followers.size(), d.phi_a_max);
    fmt::print("  {:<36} {:>12} {:>12} {:>12}  {}\n", "constraint", "value", "limit", "margin", "");
    int failed = 0;
    for (const auto& c : checks) {
      const double scale = c.unit == "km" ? 1e-3 : 1e3;  // m → km, rad → mrad
      fmt::print("  {:<36} {:>12.4f} {:>12.4f} {:>12.4f}  {} {}\n", c.constraint, c.value * scale, c.limit * scale,
                 c.margin * scale, c.unit, c.met() ? "met" : "NOT MET");
      if (!c.met()) ++failed;
    }
    if (failed > 0) {
      fmt::print("{} of {} constraints not met\n", failed, checks.size());
      throw CLI::RuntimeError(exit_design_not_met);
    }
    fmt::print("all {} constraints met\n", checks.size());
  });

  // stationkeep collocation map distance|earth|star -o FILE.csv (fleet, issue #14 item 3): the maps
  // of de Bruijn 2017 Figs. 3.3/3.4 (distance, at φ_a) and 3.11–3.14 (the Table 3.1 sensors' open
  // ends in φ_L, Problem 3.5 at φ_a = 0 or Problem 3.6 over |φ_a| ≤ --phi-a) as CSV grids.
  struct MapOptions {
    std::string kind, output, phi_i = "0.05:2:0.05", delta_omega = "-180:180:5", phi_a = "0";
  };
  auto m = std::make_shared<MapOptions>();
  auto* map = sub->add_subcommand("map",
                                  "Write a rational-plane map (phi_i, delta_omega) as CSV: 'distance' (rho_min/(a de), "
                                  "de Bruijn 2017 Figs. 3.3/3.4) or the sensor-cone open ends of 'earth' / 'star' "
                                  "(Table 3.1 C3/C4, Figs. 3.11-3.14)");
  map->add_option("kind", m->kind, "distance, earth or star")->required()->check(CLI::IsMember({"distance", "earth", "star"}));
  map->add_option("-o,--output", m->output, "CSV file to write")->required();
  map->add_option("--phi-i", m->phi_i, "phi_i axis FIRST:LAST:STEP (default 0.05:2:0.05)");
  map->add_option("--delta-omega-deg", m->delta_omega, "delta_omega axis in degrees FIRST:LAST:STEP (default -180:180:5)");
  map->add_option("--phi-a", m->phi_a,
                  "distance: phi_a of the map; earth/star: the |phi_a| bound of Problem 3.6 (0: Problem 3.5), default 0");
  map->callback([m] {
    const collocation::GridAxis phi_i = parse_axis(m->phi_i, "--phi-i", 0.0, 100.0, 1.0);
    const collocation::GridAxis omega = parse_axis(m->delta_omega, "--delta-omega-deg", -360.0, 360.0, constants::deg);
    const double phi_a = parse_phi_a(m->phi_a);
    const std::string tmp = m->output + ".partial";
    std::ofstream out(tmp);
    if (!out) throw InputError("option --output '" + m->output + "': cannot be written");
    long rows = 0;
    if (m->kind == "distance") {
      out << "phi_i,delta_omega_deg,rho_min_over_a_delta_e\n";
      for (const auto& c : collocation::distance_map(phi_a, phi_i, omega)) {
        out << fmt::format("{:.6g},{:.6g},{:.9g}\n", c.phi_i, c.delta_omega / constants::deg, c.distance);
        ++rows;
      }
    } else {
      const collocation::SensorCone cone =
          m->kind == "earth" ? collocation::earth_sensor_table_3_1() : collocation::star_sensor_table_3_1();
      out << "phi_i,delta_omega_deg,violated_at_zero,open_end_positive,open_end_negative\n";
      for (const auto& c : collocation::cone_map(cone, phi_a, phi_i, omega)) {
        out << fmt::format("{:.6g},{:.6g},{},{:.9g},{:.9g}\n", c.phi_i, c.delta_omega / constants::deg,
                           c.violated_at_zero ? 1 : 0, c.ends.positive, c.ends.negative);
        ++rows;
      }
    }
    out.close();
    if (!out) throw InputError("option --output '" + m->output + "': cannot be written");
    if (std::rename(tmp.c_str(), m->output.c_str()) != 0) throw InputError("option --output '" + m->output + "': cannot be written");
    fmt::print("{} map: {} cells written to {}\n", m->kind, rows, m->output);
  });
}

}  // namespace sk::app
