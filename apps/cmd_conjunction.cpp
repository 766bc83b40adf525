// stationkeep conjunction assess FILE.cdm [...]: per conjunction TCA, miss distance, relative
// speed, squared Mahalanobis distance, probability by each method and the warnings; --json gives
// one object per conjunction (DESIGN.md §7).
#include <fmt/core.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "sk/conjunction/assess.hpp"
#include "sk/core/error.hpp"
#include "sk/io/cdm.hpp"

namespace sk::app {
namespace {

struct AssessArgs {
  std::vector<std::string> files;
  bool json = false;
  std::string methods = "foster,chan,alfano,max";
  double hbr_m = 0.0;
  int chan_terms = 4;
  std::size_t samples = 100000;
  std::uint64_t seed = 20061992;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

nlohmann::json to_json(const conjunction::Assessment& a) {
  nlohmann::json j;
  j["file"] = a.source;
  j["tca"] = a.tca;
  j["primary"] = a.primary;
  j["secondary"] = a.secondary;
  j["miss_distance_m"] = a.miss_distance_m;
  j["relative_speed_mps"] = a.relative_speed_mps;
  j["mahalanobis_sq"] = a.mahalanobis_sq;
  j["hard_body_radius_m"] = a.hard_body_radius_m;
  j["hard_body_radius_source"] = a.hard_body_radius_source;
  j["pc"] = nlohmann::json::object();
  for (const auto& [method, value] : a.pc) j["pc"][method] = value;
  if (a.monte_carlo) {
    j["montecarlo"] = {{"samples", a.monte_carlo->samples}, {"hits", a.monte_carlo->hits},
                       {"lower_95", a.monte_carlo->lower}, {"upper_95", a.monte_carlo->upper},
                       {"window_s", a.monte_carlo->window_s}};
  }
  if (a.cdm_pc) j["cdm_pc"] = {{"value", *a.cdm_pc}, {"method", a.cdm_pc_method}};
  j["short_term"] = {{"holds", a.short_term.holds},
                     {"encounter_duration_s", a.short_term.encounter_duration_s},
                     {"path_curvature_m", a.short_term.path_curvature_m},
                     {"velocity_spread_m", a.short_term.velocity_spread_m}};
  j["warnings"] = a.warnings;
  return j;
}

void print_table(const conjunction::Assessment& a) {
  fmt::print("{}\n", a.source);
  fmt::print("  {} vs {}\n", a.primary, a.secondary);
  fmt::print("  TCA                  {}\n", a.tca);
  fmt::print("  miss distance        {:.3f} m\n", a.miss_distance_m);
  fmt::print("  relative speed       {:.3f} m/s\n", a.relative_speed_mps);
  fmt::print("  Mahalanobis^2        {:.6g}\n", a.mahalanobis_sq);
  fmt::print("  hard-body radius     {:.3f} m ({})\n", a.hard_body_radius_m, a.hard_body_radius_source);
  for (const auto& [method, value] : a.pc) fmt::print("  Pc {:<17} {:.6e}\n", method, value);
  if (a.monte_carlo) {
    fmt::print("  Monte Carlo 95 %     [{:.6e}, {:.6e}] ({} of {} samples)\n", a.monte_carlo->lower,
               a.monte_carlo->upper, a.monte_carlo->hits, a.monte_carlo->samples);
  }
  if (a.cdm_pc) fmt::print("  Pc in message        {:.6e} ({})\n", *a.cdm_pc, a.cdm_pc_method);
  for (const auto& w : a.warnings) fmt::print("  warning: {}\n", w);
}

void run_assess(const AssessArgs& args) {
  conjunction::AssessmentOptions options;
  options.methods = split(args.methods);
  options.chan_terms = args.chan_terms;
  if (args.hbr_m > 0.0) options.hard_body_radius_m = args.hbr_m;
  options.monte_carlo_samples = args.samples;
  options.monte_carlo_seed = args.seed;
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& file : args.files) {
    const conjunction::Cdm cdm = io::read_cdm_file(file);
    const conjunction::Assessment a = conjunction::assess(cdm, options);
    if (args.json) {
      all.push_back(to_json(a));
    } else {
      print_table(a);
    }
  }
  if (args.json) fmt::print("{}\n", all.dump(2));
}

}  // namespace

void register_conjunction(CLI::App& app) {
  auto* sub = app.add_subcommand("conjunction", "conjunction assessment from CCSDS CDMs");
  sub->require_subcommand(1);
  auto* assess = sub->add_subcommand("assess", "collision probability of each CDM, by several methods");
  auto args = std::make_shared<AssessArgs>();
  assess->add_option("files", args->files, "CDM files (KVN or XML)")->required()->check(CLI::ExistingFile);
  assess->add_flag("--json", args->json, "one JSON object per conjunction");
  assess->add_option("--method", args->methods,
                     "comma-separated: foster, chan, alfano, alfano_strips, patera, alfriend, max, max_scaled, "
                     "coppola3d, montecarlo")
      ->capture_default_str();
  assess->add_option("--hbr", args->hbr_m, "combined hard-body radius in m (overrides the message)");
  assess->add_option("--chan-terms", args->chan_terms, "terms of Chan's series (seed-003: 4)")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  assess->add_option("--samples", args->samples, "Monte Carlo samples")->capture_default_str();
  assess->add_option("--seed", args->seed, "Monte Carlo seed")->capture_default_str();
  assess->callback([args] { run_assess(*args); });
}

}  // namespace sk::app
