// stationkeep report RESULTS_DIR: writes RESULTS_DIR/report.html, a self-contained page (plotly.js
// of Debian python3-plotly inlined, no network needed) of the results of a run (summary table, box,
// ΔV, on-times, e/i vectors with their windows, fleet distances and sensor angles) or of a cam
// design (Δv map over the grid, the chosen manoeuvre), the kind read from its summary.json
// (sk/io/report.hpp), or of a campaign (the distributions of its runs, sk/campaign/report.hpp).
#include <fmt/core.h>

#include <exception>
#include <filesystem>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "sk/campaign/report.hpp"
#include "sk/io/report.hpp"

namespace sk::app {

void register_report(CLI::App& app) {
  struct Arguments {
    std::string directory;
    std::string plotly_js = io::default_plotly_js_path;
    double safety_distance_km = io::ReportOptions{}.safety_distance_km;
  };
  auto args = std::make_shared<Arguments>();
  auto* sub = app.add_subcommand(
      "report",
      "Write report.html (plots, offline) for the results directory of `stationkeep run`, `cam design` or `campaign`");
  sub->add_option("results_dir", args->directory,
                  "Results directory of `stationkeep run`, `stationkeep cam design` or `stationkeep campaign`")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--plotly-js", args->plotly_js, "plotly.js to inline (Debian python3-plotly)")->capture_default_str();
  sub->add_option("--safety-distance-km", args->safety_distance_km,
                  "fleets: the safety line of the pair-distance plots, in (0, 1000] km (de Bruijn 2017 Table 3.1 C2)")
      ->capture_default_str()
      ->check([](const std::string& text) -> std::string {
        // Strict: the whole text a finite number in (0, 1000] (CLI11's Range lets NaN through).
        std::size_t used = 0;
        double v = 0.0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size() || !(v > 0.0 && v <= 1000.0))
          return "expected a distance in km, above 0 and at most 1000";
        return "";
      });
  sub->callback([args] {
    // The output directory of `stationkeep campaign` holds campaign.sqlite and no summary.json.
    const std::filesystem::path dir(args->directory);
    if (std::filesystem::exists(dir / "campaign.sqlite") && !std::filesystem::exists(dir / "summary.json")) {
      const std::string path = campaign::write_campaign_report(args->directory, io::read_plotly_js(args->plotly_js));
      fmt::print("report written to {}\n", path);
      return;
    }
    io::ReportOptions options;
    options.safety_distance_km = args->safety_distance_km;
    const std::string path = io::write_report(args->directory, args->plotly_js, options);
    fmt::print("report written to {}\n", path);
  });
}

}  // namespace sk::app
