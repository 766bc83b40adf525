// stationkeep conjunction assess FILE.cdm [...]: per conjunction TCA, miss distance, relative
// speed, squared Mahalanobis distance, probability by each method and the warnings; --json gives
// one object per conjunction (DESIGN.md §7). A file that cannot be assessed is reported (stderr,
// and an object with "error" in the JSON) and the others are still assessed; the exit code is then
// exit_partial (some failed) or exit_input_error (all failed).
#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <unistd.h>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "sk/conjunction/assess.hpp"
#include "sk/core/error.hpp"
#include "sk/core/input_file.hpp"
#include "sk/io/atomic_file.hpp"
#include "sk/io/cdm.hpp"
#include "sk/io/report.hpp"
#include "sk/io/results.hpp"

namespace sk::app {
namespace {

struct AssessArgs {
  std::vector<std::string> files;
  bool json = false;
  std::string methods = "foster,chan,alfano,max";
  std::optional<std::string> hbr_m;  // text, parsed strictly below
  int chan_terms = 4;
  std::optional<std::string> samples;       // montecarlo: the count (100000); sdmc: the most (1e7)
  std::optional<std::string> rel_accuracy;  // sdmc only
  std::string seed = "20061992";
  std::optional<std::string> report;  // report (issue #18): report.html of the assessed conjunctions
  bool quiet = false;                 // no progress bar
};

// "foster,chan": the names in order; an empty name (",", "foster,,chan") is refused.
std::vector<std::string> split_methods(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = s.find(',', start);
    std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t a = item.find_first_not_of(' '), b = item.find_last_not_of(' ');
    item = a == std::string::npos ? std::string() : item.substr(a, b - a + 1);
    if (item.empty()) {
      throw InputError("option --method '" + printable(s, 80) + "': empty method name (choose from " +
                       conjunction::method_list() + ")");
    }
    out.push_back(item);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

double parse_hbr(const std::string& text) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !(v > 0.0) ||
      !(v <= conjunction::max_hard_body_radius_m)) {
    throw InputError(fmt::format("option --hbr '{}': the combined hard-body radius must be a positive length in m, "
                                 "at most {:g} m",
                                 printable(text, 40), conjunction::max_hard_body_radius_m));
  }
  return v;
}

// --rel-accuracy: the 95 % half-width of the SDMC estimate relative to it, above 0 and below 1.
double parse_rel_accuracy(const std::string& text) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !(v > 0.0) || !(v < 1.0)) {
    throw InputError(fmt::format("option --rel-accuracy '{}': give the relative 95 % half-width wanted, above 0 and "
                                 "below 1 (e.g. 0.05)",
                                 printable(text, 40)));
  }
  return v;
}

// Text from the message, made safe for a terminal (escape sequences, control bytes shown escaped).
std::string shown(const std::string& s) { return printable(s, 200); }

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
  if (a.hall3d) {
    j["hall3d"] = {{"nc", a.hall3d->nc},
                   {"pc_poisson", a.hall3d->pc_poisson},
                   {"start_s", a.hall3d->start_s},
                   {"end_s", a.hall3d->end_s},
                   {"linear_bounds_s", {a.hall3d->coppola_start_s, a.hall3d->coppola_end_s}},
                   {"orbital_period_s", a.hall3d->orbital_period_s},
                   {"span_limited_by_period", a.hall3d->span_limited_by_period},
                   {"converged", a.hall3d->converged},
                   {"rate_evaluations", a.hall3d->rate_evaluations}};
  }
  if (a.sdmc) {
    j["sdmc"] = {{"samples", a.sdmc->samples},
                 {"hits", a.sdmc->hits},
                 {"lower_95", a.sdmc->lower},
                 {"upper_95", a.sdmc->upper},
                 {"standard_error", a.sdmc->standard_error},
                 {"effective_samples", a.sdmc->effective_samples},
                 {"importance_sampling", a.sdmc->importance_sampling},
                 {"shift_sigma", a.sdmc->shift_mahalanobis},
                 {"start_s", a.sdmc->start_s},
                 {"end_s", a.sdmc->end_s},
                 {"threads", a.sdmc->threads}};
  }
  j["usage"] = {{"pc2d_assumptions_fail", a.usage.pc2d_assumptions_fail},
                {"pc3d_assumptions_fail", a.usage.pc3d_assumptions_fail},
                {"covariance_repaired", a.usage.covariance_repaired},
                {"conjunction_duration_s", a.usage.conjunction_duration_s},
                {"orbital_period_s", a.usage.orbital_period_s},
                {"reasons", a.usage.reasons}};
  if (a.cdm_pc) j["cdm_pc"] = {{"value", *a.cdm_pc}, {"method", a.cdm_pc_method}};
  j["short_term"] = {{"holds", a.short_term.holds},
                     {"encounter_duration_s", a.short_term.encounter_duration_s},
                     {"path_curvature_m", a.short_term.path_curvature_m},
                     {"velocity_spread_m", a.short_term.velocity_spread_m}};
  j["pc_clamped"] = a.clamped;
  j["warnings"] = a.warnings;
  return j;
}

void print_table(const conjunction::Assessment& a) {
  fmt::print("{}\n", shown(a.source));
  fmt::print("  {} vs {}\n", shown(a.primary), shown(a.secondary));
  fmt::print("  TCA                  {}\n", shown(a.tca));
  fmt::print("  miss distance        {:.3f} m\n", a.miss_distance_m);
  fmt::print("  relative speed       {:.3f} m/s\n", a.relative_speed_mps);
  fmt::print("  Mahalanobis^2        {:.6g}\n", a.mahalanobis_sq);
  fmt::print("  hard-body radius     {:.3f} m ({})\n", a.hard_body_radius_m, a.hard_body_radius_source);
  for (const auto& [method, value] : a.pc) fmt::print("  Pc {:<17} {:.6e}\n", method, value);
  if (a.monte_carlo) {
    fmt::print("  Monte Carlo 95 %     [{:.6e}, {:.6e}] ({} of {} samples)\n", a.monte_carlo->lower,
               a.monte_carlo->upper, a.monte_carlo->hits, a.monte_carlo->samples);
  }
  if (a.hall3d) {
    fmt::print("  Hall 3D Nc           {:.6e} over [{:.6g}, {:.6g}] s about TCA ({} rate evaluations)\n", a.hall3d->nc,
               a.hall3d->start_s, a.hall3d->end_s, a.hall3d->rate_evaluations);
  }
  if (a.sdmc) {
    fmt::print("  SDMC 95 %            [{:.6e}, {:.6e}] ({} hits of {} samples{})\n", a.sdmc->lower, a.sdmc->upper,
               a.sdmc->hits, a.sdmc->samples, a.sdmc->importance_sampling ? ", importance sampling" : "");
  }
  for (const auto& reason : a.usage.reasons) fmt::print("  usage: {}\n", reason);
  if (a.cdm_pc) fmt::print("  Pc in message        {:.6e} ({})\n", *a.cdm_pc, shown(a.cdm_pc_method));
  for (const auto& w : a.warnings) fmt::print("  warning: {}\n", printable(w, 1000));
}

int run_assess(const AssessArgs& args) {
  conjunction::AssessmentOptions options;
  options.methods = split_methods(args.methods);
  options.chan_terms = args.chan_terms;
  if (args.hbr_m) options.hard_body_radius_m = parse_hbr(*args.hbr_m);
  if (args.samples) {
    const std::size_t n = parse_count(*args.samples, "--samples", 1, conjunction::max_monte_carlo_samples);
    options.monte_carlo_samples = n;
    options.sdmc_max_samples = n;
    options.sdmc_rel_accuracy = 0.0;  // exactly that many, unless --rel-accuracy is given too
  }
  if (args.rel_accuracy) options.sdmc_rel_accuracy = parse_rel_accuracy(*args.rel_accuracy);
  // The simulated-dynamics Monte Carlo can run for tens of seconds: the run's progress bar with its
  // ETA, on a terminal only (as `stationkeep run` and `conjunction screen`).
  if (!args.quiet && isatty(STDERR_FILENO)) options.sdmc_progress = io::terminal_progress_bar(std::cerr);
  options.monte_carlo_seed = parse_count(args.seed, "--seed", 0, std::numeric_limits<std::uint64_t>::max());
  conjunction::check_options(options);  // every option error before the first file
  // report (issue #18) — begin: plotly.js read before the work, so that a missing python3-plotly
  // stops the command first.
  if (args.report) {
    const std::filesystem::path page(*args.report), parent = page.has_parent_path() ? page.parent_path() : ".";
    if (args.report->empty() || !page.has_filename() || !std::filesystem::is_directory(parent))
      throw InputError("option --report '" + printable(*args.report, 200) +
                       "': expected a file name in an existing directory");
  }
  const std::string plotly_js = args.report ? io::read_plotly_js() : std::string();
  std::vector<conjunction::Assessment> assessed;
  // report (issue #18) — end

  nlohmann::json all = nlohmann::json::array();
  int input_failures = 0, internal_failures = 0;
  for (const std::string& file : args.files) {
    try {
      const conjunction::Cdm cdm = io::read_cdm_file(file);
      const conjunction::Assessment a = conjunction::assess(cdm, options);
      if (args.report) assessed.push_back(a);  // report (issue #18)
      if (args.json) {
        all.push_back(to_json(a));
      } else {
        print_table(a);
      }
    } catch (const std::exception& e) {
      const bool input = dynamic_cast<const InputError*>(&e) != nullptr;
      (input ? input_failures : internal_failures) += 1;
      const std::string message = printable(e.what(), 2000);
      fmt::print(stderr, "stationkeep: {}: {}\n", input ? "input error" : "error", message);
      if (args.json) all.push_back({{"file", printable(file, 1000)}, {"error", message}});
    }
    std::fflush(stdout);
  }
  // Every string went through printable() or was checked as UTF-8 by the reader; replace is a
  // last guard so that a JSON document is always printed.
  if (args.json) fmt::print("{}\n", all.dump(2, ' ', false, nlohmann::json::error_handler_t::replace));
  // report (issue #18) — begin: the page of every conjunction assessed (none: no page).
  if (args.report && !assessed.empty()) {
    io::write_file_atomically(*args.report, io::conjunction_report_html(assessed, plotly_js));
    fmt::print(stderr, "report written to {}\n", *args.report);
  }
  // report (issue #18) — end
  const int failures = input_failures + internal_failures;
  if (failures == 0) return exit_ok;
  if (internal_failures > 0) return exit_internal_error;
  if (failures == static_cast<int>(args.files.size())) return exit_input_error;
  return exit_partial;
}

}  // namespace

// `conjunction screen`, in apps/cmd_conjunction_screen.cpp.
void register_conjunction_screen(CLI::App& conjunction);

void register_conjunction(CLI::App& app) {
  auto* sub = app.add_subcommand("conjunction", "conjunction screening and assessment (CCSDS CDMs)");
  sub->require_subcommand(1);
  auto* assess = sub->add_subcommand("assess", "collision probability of each CDM, by several methods");
  auto args = std::make_shared<AssessArgs>();
  // Existence is checked per file by the reader, so that one missing file does not stop the batch.
  assess->add_option("files", args->files, "CDM files (KVN or XML)")->required();
  assess->add_flag("--json", args->json, "one JSON object per conjunction");
  assess->add_option("--method", args->methods,
                     "comma-separated: foster, chan, alfano, alfano_strips, patera, alfriend, max, max_scaled, "
                     "coppola3d, montecarlo, hall3d, sdmc")
      ->capture_default_str();
  assess->add_option("--hbr", args->hbr_m, "combined hard-body radius in m, above 0 and at most 10000 (overrides the message)");
  assess->add_option("--chan-terms", args->chan_terms, "terms of Chan's series, 1 to 1000 (Dani 2022: 4)")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  assess->add_option("--samples", args->samples,
                     fmt::format("Monte Carlo samples, 1 to {} (montecarlo: default 100000; sdmc: exactly this many, "
                                 "or at most this many with --rel-accuracy; default at most 1e7)",
                                 conjunction::max_monte_carlo_samples));
  assess->add_flag("-q,--quiet", args->quiet, "No progress bar (sdmc)");
  assess->add_option("--rel-accuracy", args->rel_accuracy,
                     "sdmc: stop when the 95 % half-width is below this fraction of Pc (default 0.1)");
  assess->add_option("--seed", args->seed, "Monte Carlo seed (montecarlo, sdmc), 0 to 2^64-1")->capture_default_str();
  // report (issue #18)
  assess->add_option("--report", args->report,
                     "also write this HTML file: encounter plane and Pc by method per conjunction (offline)");
  assess->callback([args] {
    const int code = run_assess(*args);
    if (code != exit_ok) throw CLI::RuntimeError(code);
  });
  register_conjunction_screen(*sub);
}

}  // namespace sk::app
