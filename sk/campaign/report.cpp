#include "sk/campaign/report.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sk/campaign/summarize.hpp"
#include "sk/io/atomic_file.hpp"
#include "sk/io/report.hpp"

namespace sk::campaign {

namespace {

using nlohmann::json;

// What each figure is, for the plot titles and axes.
const std::map<std::string, std::pair<std::string, std::string>>& figure_labels() {
  static const std::map<std::string, std::pair<std::string, std::string>> labels = {
      {"dv_total_mps", {"ΔV, total", "m/s"}},
      {"dv_ns_mps", {"ΔV, north–south", "m/s"}},
      {"dv_ew_mps", {"ΔV, east–west", "m/s"}},
      {"firings_total", {"Firings", "count"}},
      {"propellant_kg", {"Propellant", "kg"}},
      {"max_abs_longitude_offset_deg", {"Maximum longitude deviation", "deg"}},
      {"max_abs_latitude_deg", {"Maximum latitude", "deg"}},
      {"time_outside_box_s", {"Time outside the box", "s"}}};
  return labels;
}

std::string number(double v) { return fmt::format("{:.6g}", v); }

}  // namespace

std::string campaign_report_html(const std::string& database, const std::string& plotly_js) {
  const CampaignStatistics st = summarize(database);
  std::string intro = fmt::format(
      "<p>Campaign <b>{}</b>: {} cases, {} finished, {} failed (<code>{}</code>). One box per parameter case "
      "and satellite over its Monte Carlo runs, every run a point; the marginal groups (“all cases”) pool every "
      "case with one value of a varied key. The statistics are those of <code>stationkeep campaign summarize</code>.</p>\n",
      io::html_escape(st.name), st.cases, st.finished, st.failed, io::html_escape(database));
  // Box names: "case 3" for a parameter case (its overrides are listed below the plots), the key
  // and value for a marginal group, with the satellite when the campaign has several.
  std::vector<std::string> satellites, cases;
  for (const FigureStatistics& r : st.rows) {
    if (std::find(satellites.begin(), satellites.end(), r.satellite) == satellites.end()) satellites.push_back(r.satellite);
    if (r.group.rfind("case ", 0) == 0 && std::find(cases.begin(), cases.end(), r.group) == cases.end())
      cases.push_back(r.group);
  }
  auto box_name = [&](const FigureStatistics& r) {
    std::string name = r.group;
    if (name.rfind("case ", 0) == 0) name = name.substr(0, name.find(':'));
    const std::string all = " (all cases)";
    if (name.size() > all.size() && name.compare(name.size() - all.size(), all.size(), all) == 0)
      name = name.substr(0, name.size() - all.size()) + " (all)";
    return satellites.size() > 1 ? name + " — " + r.satellite : name;
  };
  std::string body;
  json plots = json::array();
  for (const std::string& figure : summary_figures()) {
    json traces = json::array();
    for (const FigureStatistics& r : st.rows) {
      if (r.figure != figure || r.values.empty()) continue;
      const std::string name = box_name(r);
      traces.push_back({{"type", "box"}, {"name", name}, {"y", r.values}, {"boxpoints", "all"}, {"jitter", 0.3},
                        {"pointpos", 0}, {"boxmean", true}});
    }
    if (traces.empty()) continue;
    const auto& [title, unit] = figure_labels().at(figure);
    const std::string id = "campaign-" + figure;
    plots.push_back({{"id", id},
                     {"data", traces},
                     {"layout",
                      {{"title", title},
                       {"showlegend", false},
                       {"yaxis", {{"title", unit}}},
                       {"xaxis", {{"automargin", true}}},
                       {"height", 480}}}});
    body += fmt::format("<h2>{}</h2>\n<div id=\"{}\" class=\"plot\"></div>\n", io::html_escape(title), id);
  }
  body += "<h2>Parameter cases</h2>\n<table class=\"summary\">\n";
  for (const std::string& c : cases) {
    const std::size_t colon = c.find(':');
    body += fmt::format("<tr><th>{}</th><td style=\"text-align:left\">{}</td></tr>\n", io::html_escape(c.substr(0, colon)),
                        colon == std::string::npos ? "the base scenario" : io::html_escape(c.substr(colon + 2)));
  }
  body += "</table>\n";
  body += "<h2>Statistics</h2>\n<table class=\"summary\">\n<tr><th>group</th><th>satellite</th><th>figure</th>"
          "<th>runs</th><th>mean</th><th>std</th><th>min</th><th>median</th><th>p90</th><th>max</th></tr>\n";
  for (const FigureStatistics& r : st.rows)
    body += fmt::format("<tr><th>{}</th><th>{}</th><th>{}</th><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                        "<td>{}</td><td>{}</td></tr>\n",
                        io::html_escape(r.group), io::html_escape(r.satellite), r.figure, r.count, number(r.mean),
                        number(r.std_dev), number(r.min), number(r.median), number(r.p90), number(r.max));
  body += "</table>\n";
  if (!st.failures.empty()) {
    body += "<h2>Failed cases</h2>\n<table class=\"summary\">\n";
    for (const auto& [k, error] : st.failures)
      body += fmt::format("<tr><th>case {}</th><td style=\"text-align:left\">{}</td></tr>\n", k, io::html_escape(error));
    body += "</table>\n";
  }
  return io::report_page_html("stationkeep campaign " + st.name, intro, body,
                              plots.dump(-1, ' ', false, json::error_handler_t::replace), plotly_js);
}

std::string write_campaign_report(const std::string& directory, const std::string& plotly_js) {
  const std::filesystem::path dir(directory);
  const std::string html = campaign_report_html((dir / "campaign.sqlite").string(), plotly_js);
  const std::string path = (dir / "report.html").string();
  io::write_file_atomically(path, html);
  return path;
}

}  // namespace sk::campaign
