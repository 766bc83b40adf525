// The visual reports (issue #18): one self-contained report.html with plotly.js (Debian
// python3-plotly, /usr/share/python3-plotly/plotly.js) inlined, so that the page opens offline.
//   - A closed-loop run (`stationkeep run --report`, `stationkeep report DIR`), from summary.json,
//     timeline.csv, maneuvers.csv (DESIGN.md §7): per satellite the summary table, longitude
//     deviation and latitude against time with the box and the time outside it, ΔV per burn and
//     cumulative ΔV by purpose, the thruster on-times, the e and i vector paths with the planner's
//     windows (the SPP circle, de Bruijn 2017 §4.4) and, for followers, e and i relative to the
//     leader with the windows of de Bruijn 2017 Problem 5.1; for fleets, from ephemeris.oem, the pair
//     distances (3D and radial–normal, eq. 3.9) against time with the safety distance and the
//     sensors' off-boresight angles (Table 3.1 C2–C4).
//   - An avoidance design (`stationkeep cam design`, detected by summary.json's grid_points): the Δv
//     map over the (Δθ1, Δθ2) grid with the chosen manoeuvre, and its acceleration profile
//     (Dani 2022 §3.3).
//   - Conjunctions (`stationkeep conjunction assess --report`): the encounter plane with the
//     covariance ellipses, hard-body circle and miss vector, and Pc by method (Dani 2022 §2.4).
// The plotted numbers are the files' numbers. Opened with the address ending in #plotted, the page
// writes what it drew into <pre id="plotted"> (for the headless-browser test).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sk/conjunction/assess.hpp"

namespace sk::io {

// Where the Debian package python3-plotly puts plotly.js (plotly.js 2.6.3 in Debian 12).
inline constexpr const char* default_plotly_js_path = "/usr/share/python3-plotly/plotly.js";

struct ReportOptions {
  // The pair-distance plots' safety line: de Bruijn 2017 Table 3.1 C2 (radial–normal ≥ 5 km).
  double safety_distance_km = 5.0;
};

// The report.html text of the results in `results_directory` (a run's or a cam design's), with
// `plotly_js` (the library's source text) inlined. The box, the windows and the sensors come from
// the scenario named by summary.json's scenario_source (the embedded default, or a file that can
// still be read); without it they are not drawn. Throws InputError naming the file and line for a
// missing or malformed results file.
std::string report_html(const std::string& results_directory, const std::string& plotly_js,
                        const ReportOptions& options = {});

// The page of `stationkeep conjunction assess --report`: one section per assessment.
std::string conjunction_report_html(const std::vector<conjunction::Assessment>& assessments,
                                    const std::string& plotly_js);

// The text of plotly.js at `plotly_js_path` (InputError naming the file when it is missing, e.g.
// python3-plotly not installed).
std::string read_plotly_js(const std::string& plotly_js_path = default_plotly_js_path);

// The report of `results_directory` with an already read plotly.js, written atomically to
// <results_directory>/report.html; returns its path.
std::string write_report_with(const std::string& results_directory, const std::string& plotly_js,
                              const ReportOptions& options = {});

// The page of a report built elsewhere (the campaign report, sk/campaign/report.hpp), drawn and
// read back (#plotted) like the others: `plots_json` is a JSON array of {"id", "data", "layout"}
// objects (plotly's), `body_html` holds a <div id="..." class="plot"> for each.
std::string report_page_html(const std::string& title, const std::string& intro_html, const std::string& body_html,
                             const std::string& plots_json, const std::string& plotly_js);
// Text for HTML: & < > " escaped.
std::string html_escape(std::string_view text);

// Reads plotly.js from `plotly_js_path`, writes <results_directory>/report.html (atomically) and
// returns its path.
std::string write_report(const std::string& results_directory, const std::string& plotly_js_path = default_plotly_js_path,
                         const ReportOptions& options = {});

}  // namespace sk::io
