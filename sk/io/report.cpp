#include "sk/io/report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/core/input_file.hpp"
#include "sk/io/atomic_file.hpp"
#include "sk/io/oem.hpp"
#include "sk/io/scenario.hpp"
#include "sk/orbit/local_frames.hpp"

namespace sk::io {

namespace {

using nlohmann::json;

constexpr std::size_t max_results_file = std::size_t(1) << 30;  // 1 GiB: a 15-year hourly fleet fits
constexpr std::size_t max_plotly_js = std::size_t(64) << 20;

// One CSV record (RFC 4180 quoting, as sk/io/results.cpp writes names).
std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// A CSV file as columns by header name, rows grouped by the first column (the satellite).
struct CsvTable {
  std::vector<std::string> header;
  std::map<std::string, std::vector<std::vector<std::string>>> rows_by_satellite;
  std::vector<std::string> satellites;  // in file order
};

CsvTable read_csv(const std::string& path) {
  const std::string text = read_text_file(path, max_results_file, "results CSV");
  CsvTable t;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> fields = split_csv(line);
    if (line_no == 1) {
      t.header = std::move(fields);
      continue;
    }
    if (fields.size() != t.header.size())
      throw InputError(path, line_no, "", fmt::format("{} fields, the header has {}", fields.size(), t.header.size()));
    fields.push_back(std::to_string(line_no));  // the record's line, for messages
    if (!t.rows_by_satellite.count(fields[0])) t.satellites.push_back(fields[0]);
    t.rows_by_satellite[fields[0]].push_back(std::move(fields));
  }
  if (t.header.empty()) throw InputError(path, 1, "", "empty file (no header)");
  return t;
}

std::size_t column(const CsvTable& t, const std::string& name, const std::string& path) {
  for (std::size_t i = 0; i < t.header.size(); ++i)
    if (t.header[i] == name) return i;
  throw InputError(path, 1, name, "column missing from the header");
}

// A numeric column of one satellite's rows (the CSV's decimal text read as double; written back to
// the page by nlohmann's shortest round-trip form, so the page shows the file's numbers).
json numbers(const CsvTable& t, const std::vector<std::vector<std::string>>& rows, const std::string& name,
             const std::string& path) {
  const std::size_t c = column(t, name, path);
  json a = json::array();
  for (const auto& r : rows) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(r[c], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != r[c].size() || !std::isfinite(v)) throw InputError(path, std::stoi(r.back()), name, "'" + printable(r[c], 40) + "' is not a finite number");
    a.push_back(v);
  }
  return a;
}
json texts(const CsvTable& t, const std::vector<std::vector<std::string>>& rows, const std::string& name,
           const std::string& path) {
  const std::size_t c = column(t, name, path);
  json a = json::array();
  for (const auto& r : rows) a.push_back(r[c]);
  return a;
}

// JSON inside <script>: "</" must not appear (it would end the script element).
std::string script_json(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<') o += "\\u003c";
    else o += s[i];
  }
  return o;
}

// ---- the page: plots as plotly (data, layout) pairs, drawn by one generic script ------------------

struct Plot {
  std::string id;
  json data = json::array();
  json layout = json::object();
};

struct Page {
  std::string title;
  std::string intro;  // HTML
  std::string body;   // HTML, with a <div id=...> per plot
  std::vector<Plot> plots;
};

std::string plot_div(const Plot& p) { return fmt::format("<div id=\"{}\" class=\"plot\"></div>\n", p.id); }

// Draws every plot; with the address ending in #plotted, it then writes what plotly holds and drew
// for each plot (gd.data, gd.layout.shapes, the count of drawn SVG marks) into <pre id="plotted">,
// so that a test reads the plotted numbers back from the rendered page (tests/python/test_report.py).
constexpr const char* page_script = R"JS(
const drawn = PLOTS.map(p => Plotly.newPlot(p.id, p.data, p.layout, {responsive: true}));
Promise.all(drawn).then(() => {
  if (location.hash !== "#plotted") return;
  const keys = ["name", "type", "mode", "orientation", "x", "y", "z", "base", "text"];
  const out = PLOTS.map(p => {
    const gd = document.getElementById(p.id);
    const marks = gd.querySelectorAll(
      ".scatterlayer path.js-line, .scatterlayer path.point, .barlayer path, .boxlayer path, .heatmaplayer image, .hm image");
    let nonempty = 0;
    for (const m of marks) if (m.tagName === "image" || (m.getAttribute("d") || "").length > 2) ++nonempty;
    return {id: p.id, marks: nonempty, shapes: (gd.layout.shapes || []).map(s => ({y0: s.y0, y1: s.y1})),
            traces: gd.data.map(t => Object.fromEntries(keys.filter(k => t[k] !== undefined).map(k => [k, t[k]])))};
  });
  const pre = document.createElement("pre");
  pre.id = "plotted";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
)JS";

std::string render(const Page& page, const std::string& plotly_js) {
  json plots = json::array();
  for (const auto& p : page.plots) plots.push_back({{"id", p.id}, {"data", p.data}, {"layout", p.layout}});
  return report_page_html(page.title, page.intro, page.body, plots.dump(-1, ' ', false, json::error_handler_t::replace),
                          plotly_js);
}

std::string table_row(const std::string& label, const std::string& value) {
  return fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", label, html_escape(value));
}

std::string number_or_dash(const json& j, const char* key, const char* fmt_spec) {
  if (!j.contains(key) || !j[key].is_number()) return "—";
  return fmt::format(fmt::runtime(fmt_spec), j[key].get<double>());
}

json read_summary(const std::string& path) {
  try {
    return json::parse(read_text_file(path, max_results_file, "summary.json"));
  } catch (const json::parse_error& e) {
    throw InputError(path, 0, "", std::string("not JSON: ") + e.what());
  }
}

json line_trace(json x, json y, const std::string& name, json extra = json::object()) {
  json t = {{"x", std::move(x)}, {"y", std::move(y)}, {"name", name}, {"type", "scatter"}, {"mode", "lines"},
            {"line", {{"width", 1}}}};
  t.update(extra);
  return t;
}

// A window drawn as a closed polygon of 96 sides (a trace, so that it is named in the legend).
json circle_trace(const std::string& name, double cx, double cy, double r, const std::string& dash = "dash") {
  json x = json::array(), y = json::array();
  for (int k = 0; k <= 96; ++k) {
    const double a = 2.0 * constants::pi * k / 96.0;
    x.push_back(cx + r * std::cos(a));
    y.push_back(cy + r * std::sin(a));
  }
  return line_trace(x, y, name, {{"line", {{"width", 1}, {"dash", dash}, {"color", "red"}}}, {"hoverinfo", "name"}});
}

json horizontal_line(double y, const std::string& axis = "y") {
  return {{"type", "line"},        {"xref", "paper"}, {"x0", 0}, {"x1", 1}, {"yref", axis}, {"y0", y}, {"y1", y},
          {"line", {{"color", "red"}, {"dash", "dash"}, {"width", 1}}}};
}

// ---- closed-loop runs ---------------------------------------------------------------------------

std::optional<sim::Scenario> run_scenario(const std::string& scenario_source) {
  try {
    if (scenario_source == default_scenario().source) return default_scenario();
    if (std::filesystem::is_regular_file(scenario_source)) return read_scenario(scenario_source);
  } catch (const Error&) {
    // The report still shows every number of the files; only what the scenario adds is missing.
  }
  return std::nullopt;
}

struct Window {
  std::string name;
  double cx = 0.0, cy = 0.0, r = 0.0;
};

// The planners' eccentricity- and inclination-vector windows of one satellite, as its scenario sets
// them (the results files do not carry them): the SPP circle of radius r_SPP about the e offset
// (conventional planner, de Bruijn 2017 §4.4; convex with spp, §4.5), the convex planner's e window
// of radius e_tolerance about the SPP point (drawn as the envelope r_SPP ± e_tolerance it sweeps) or
// about the offset, its i window, and the latitude box as |i| = half-width.
void run_windows(const sim::SatelliteScenario& sat, const sim::Scenario& scenario, std::vector<Window>& e,
                 std::vector<Window>& i) {
  if (const auto* c = std::get_if<sim::ConventionalSettings>(&sat.planner)) {
    const auto& p = c->planner;
    e.push_back({fmt::format("SPP circle, r = {:g}", p.spp_radius), p.e_offset.x(), p.e_offset.y(), p.spp_radius});
  } else if (const auto* v = std::get_if<geo::ConvexSettings>(&sat.planner)) {
    if (v->spp) {
      e.push_back({fmt::format("SPP circle, r = {:g}", v->spp_radius), v->e_offset.x(), v->e_offset.y(), v->spp_radius});
      if (v->e_tolerance > 0.0) {
        e.push_back({fmt::format("e window (±{:g} about the SPP point)", v->e_tolerance), v->e_offset.x(),
                     v->e_offset.y(), v->spp_radius + v->e_tolerance});
        if (v->e_tolerance < v->spp_radius)
          e.push_back({"", v->e_offset.x(), v->e_offset.y(), v->spp_radius - v->e_tolerance});
      }
    } else if (v->e_tolerance > 0.0) {
      e.push_back({fmt::format("e window, r = {:g}", v->e_tolerance), v->e_offset.x(), v->e_offset.y(), v->e_tolerance});
    }
    if (v->i_tolerance > 0.0)
      i.push_back({fmt::format("i window, r = {:g} rad", v->i_tolerance), v->i_offset.x(), v->i_offset.y(), v->i_tolerance});
  }
  if (sat.slot && *sat.slot < scenario.slots.size()) {
    const double w = scenario.slots[*sat.slot].slot.latitude_half_width;
    i.push_back({fmt::format("latitude box, |i| = {:g} rad", w), 0.0, 0.0, w});
  }
}

std::string run_summary_rows(const json& sat) {
  std::string s;
  s += table_row("planner", sat.value("planner", ""));
  s += table_row("ΔV total [m/s]", number_or_dash(sat, "dv_total_mps", "{:.3f}"));
  s += table_row("ΔV north-south [m/s]", number_or_dash(sat, "dv_ns_mps", "{:.3f}"));
  s += table_row("ΔV east-west [m/s]", number_or_dash(sat, "dv_ew_mps", "{:.3f}"));
  s += table_row("firings", number_or_dash(sat, "firings_total", "{:.0f}"));
  s += table_row("propellant [kg]", number_or_dash(sat, "propellant_kg", "{:.3f}"));
  s += table_row("max |longitude deviation| [deg]", number_or_dash(sat, "max_abs_lon_dev_deg", "{:.4f}"));
  s += table_row("max |latitude| [deg]", number_or_dash(sat, "max_abs_lat_deg", "{:.4f}"));
  s += table_row("time outside the box [s]", number_or_dash(sat, "time_outside_box_s", "{:.0f}"));
  if (sat.contains("sensors"))
    for (const auto& m : sat["sensors"])
      s += table_row("min off-boresight " + m.value("name", "") + " [deg]",
                     number_or_dash(m, "min_off_boresight_deg", "{:.3f}"));
  return s;
}

json vector_path_layout(const std::string& title, const std::string& xt, const std::string& yt) {
  return {{"title", title},
          {"height", 520},
          {"xaxis", {{"title", xt}, {"exponentformat", "e"}}},
          {"yaxis", {{"title", yt}, {"exponentformat", "e"}, {"scaleanchor", "x"}}},
          {"hovermode", "closest"}};
}

// Pair distances against time, from the truth ephemeris (ephemeris.oem, one segment per satellite
// at common epochs): the 3D distance and the radial–normal distance that collocation designs bound
// (de Bruijn 2017 eq. 3.9), with the safety distance; and each sensor's off-boresight angle to every
// other satellite with its half-angle (Table 3.1 C3/C4), when the scenario names the sensors.
void add_fleet_plots(const std::string& dir, const json& summary, const std::optional<sim::Scenario>& scenario,
                     const ReportOptions& options, Page& page) {
  const std::string oem_path = (std::filesystem::path(dir) / "ephemeris.oem").string();
  const Oem oem = read_oem(oem_path);
  std::vector<const OemSegment*> segments;
  for (const auto& sat : summary["satellites"]) {
    const std::string name = sat.value("name", "");
    const OemSegment* found = nullptr;
    for (const auto& s : oem.segments)
      if (s.metadata.object_name == name) found = &s;
    if (!found) throw InputError(oem_path, 0, "OBJECT_NAME", "no segment for satellite '" + printable(name, 80) + "' of summary.json");
    segments.push_back(found);
  }
  // The states of b at the epochs of a (the run writes every segment on one grid).
  auto common = [](const OemSegment& a, const OemSegment& b) {
    std::vector<std::pair<const OemStateLine*, const OemStateLine*>> out;
    std::size_t j = 0;
    for (const auto& s : a.states) {
      while (j < b.states.size() && b.states[j].epoch - s.epoch < -1e-6) ++j;
      if (j < b.states.size() && std::abs(b.states[j].epoch - s.epoch) <= 1e-6) out.emplace_back(&s, &b.states[j]);
    }
    return out;
  };
  auto cartesian = [](const OemStateLine& l) { return orbit::CartesianState<double>{l.state.head<3>(), l.state.tail<3>()}; };

  Plot distances{"pairs-distance"}, radial_normal{"pairs-radial-normal"};
  for (std::size_t i = 0; i < segments.size(); ++i)
    for (std::size_t j = i + 1; j < segments.size(); ++j) {
      json t = json::array(), d = json::array(), rn = json::array();
      for (const auto& [a, b] : common(*segments[i], *segments[j])) {
        t.push_back(a->epoch.to_iso(TimeScale::UTC, 3));
        d.push_back((a->state.head<3>() - b->state.head<3>()).norm() / 1e3);
        const Vec3d rtn = orbit::relative_state_rtn(cartesian(*a), cartesian(*b)).r;
        rn.push_back(std::hypot(rtn(0), rtn(2)) / 1e3);
      }
      const std::string pair = segments[i]->metadata.object_name + "–" + segments[j]->metadata.object_name;
      distances.data.push_back(line_trace(t, d, pair));
      radial_normal.data.push_back(line_trace(t, rn, pair));
    }
  const std::string safety = fmt::format("safety distance {:g} km", options.safety_distance_km);
  distances.layout = {{"title", "pair distances (3D) from ephemeris.oem; dashed: the " + safety},
                      {"height", 460},
                      {"yaxis", {{"title", "distance [km]"}, {"rangemode", "tozero"}}},
                      {"hovermode", "x unified"},
                      {"shapes", {horizontal_line(options.safety_distance_km)}}};
  radial_normal.layout = {{"title", "pair radial–normal distances (de Bruijn 2017 eq. 3.9, RTN of the first); dashed: the " +
                                        safety + " (Table 3.1 C2)"},
                          {"height", 460},
                          {"yaxis", {{"title", "radial–normal distance [km]"}, {"rangemode", "tozero"}}},
                          {"hovermode", "x unified"},
                          {"shapes", {horizontal_line(options.safety_distance_km)}}};
  page.body += "<section><h2>Fleet</h2>\n";
  if (summary.contains("fleet") && summary["fleet"].is_object()) {
    const json& f = summary["fleet"];
    page.body += "<table class=\"summary\">\n";
    page.body += table_row("min distance [km] (pairs.csv, metric grid)", number_or_dash(f, "min_distance_km", "{:.3f}"));
    page.body += table_row("min radial–normal distance [km]", number_or_dash(f, "min_radial_normal_distance_km", "{:.3f}"));
    page.body += "</table>\n";
  }
  page.body += plot_div(distances) + plot_div(radial_normal);
  page.plots.push_back(std::move(distances));
  page.plots.push_back(std::move(radial_normal));

  for (std::size_t i = 0; scenario && i < segments.size(); ++i) {
    const sim::SatelliteScenario* carrier = nullptr;
    for (const auto& s : scenario->satellites)
      if (s.name == segments[i]->metadata.object_name) carrier = &s;
    if (!carrier || carrier->sensors.empty()) continue;
    Plot angles{fmt::format("boresight-{}", i)};
    angles.layout = {{"title", carrier->name + ": off-boresight angle of every other satellite; dashed: the half-angles"},
                     {"height", 460},
                     {"yaxis", {{"title", "off-boresight angle [deg]"}, {"rangemode", "tozero"}}},
                     {"hovermode", "x unified"},
                     {"shapes", json::array()}};
    for (const auto& sensor : carrier->sensors) {
      angles.layout["shapes"].push_back(horizontal_line(sensor.cone.half_angle / constants::deg));
      for (std::size_t j = 0; j < segments.size(); ++j) {
        if (j == i) continue;
        json t = json::array(), a = json::array();
        for (const auto& [c, o] : common(*segments[i], *segments[j])) {
          const Vec3d rho = orbit::relative_state_rtn(cartesian(*c), cartesian(*o)).r;
          t.push_back(c->epoch.to_iso(TimeScale::UTC, 3));
          a.push_back(std::acos(std::clamp(rho.dot(sensor.cone.boresight) / rho.norm(), -1.0, 1.0)) / constants::deg);
        }
        angles.data.push_back(line_trace(t, a, sensor.name + " → " + segments[j]->metadata.object_name));
      }
    }
    page.body += plot_div(angles);
    page.plots.push_back(std::move(angles));
  }
  page.body += "</section>\n";
}

void add_run_report(const std::string& dir, const json& summary, const ReportOptions& options, Page& page) {
  namespace fs = std::filesystem;
  const std::string summary_path = (fs::path(dir) / "summary.json").string();
  const std::string timeline_path = (fs::path(dir) / "timeline.csv").string();
  const std::string maneuvers_path = (fs::path(dir) / "maneuvers.csv").string();
  if (!summary.contains("satellites") || !summary["satellites"].is_array())
    throw InputError(summary_path, 0, "satellites", "missing: not a stationkeep summary.json");
  const CsvTable timeline = read_csv(timeline_path);
  const CsvTable maneuvers = read_csv(maneuvers_path);
  const std::optional<sim::Scenario> scenario = run_scenario(summary.value("scenario_source", ""));
  auto scenario_satellite = [&](const std::string& name) -> const sim::SatelliteScenario* {
    if (scenario)
      for (const auto& s : scenario->satellites)
        if (s.name == name) return &s;
    return nullptr;
  };
  page.title = "stationkeep report: " + summary.value("scenario", std::string("run"));
  page.intro = fmt::format(
      "<p>{} to {} UTC, {} days; seed {}. From summary.json, timeline.csv, maneuvers.csv{} of {}{}.</p>\n",
      html_escape(summary.value("start_utc", "")), html_escape(summary.value("end_utc", "")),
      summary.contains("duration_days") ? fmt::format("{:g}", summary["duration_days"].get<double>()) : std::string("?"),
      summary.contains("seed") ? summary["seed"].dump() : std::string("?"),
      summary["satellites"].size() > 1 ? " and ephemeris.oem" : "", html_escape(dir),
      scenario ? "; the box, the windows and the sensors from the scenario " + html_escape(scenario->source)
               : std::string("; the run's scenario cannot be read, so the box, the windows and the sensors are not drawn"));

  // A fleet's pair distances and sensor angles first: the overview before each satellite's plots.
  if (summary["satellites"].size() > 1) add_fleet_plots(dir, summary, scenario, options, page);

  static const std::vector<std::vector<std::string>> none;
  std::map<std::string, std::map<std::string, std::array<double, 4>>> ei_by_epoch;  // satellite → epoch → ex ey ix iy
  for (const auto& sat : summary["satellites"]) {
    const std::string name = sat.value("name", "");
    const std::size_t id = &sat - &summary["satellites"][0];
    const auto& tl = timeline.rows_by_satellite.count(name) ? timeline.rows_by_satellite.at(name) : none;
    const auto& mv = maneuvers.rows_by_satellite.count(name) ? maneuvers.rows_by_satellite.at(name) : none;
    const json epoch = texts(timeline, tl, "epoch_utc", timeline_path);
    const json lon = numbers(timeline, tl, "longitude_deg", timeline_path);
    const json lat = numbers(timeline, tl, "latitude_deg", timeline_path);
    const json ex = numbers(timeline, tl, "ex", timeline_path), ey = numbers(timeline, tl, "ey", timeline_path);
    const json ix = numbers(timeline, tl, "ix_rad", timeline_path), iy = numbers(timeline, tl, "iy_rad", timeline_path);
    for (std::size_t k = 0; k < epoch.size(); ++k)
      ei_by_epoch[name][epoch[k].get<std::string>()] = {ex[k].get<double>(), ey[k].get<double>(), ix[k].get<double>(),
                                                        iy[k].get<double>()};
    const sim::SatelliteScenario* sc = scenario_satellite(name);
    page.body += fmt::format("<section><h2>{}</h2>\n<table class=\"summary\">\n{}</table>\n", html_escape(name),
                             run_summary_rows(sat));

    // Longitude deviation and latitude with the box; samples outside it marked.
    Plot box{fmt::format("box-{}", id)};
    box.data.push_back(line_trace(epoch, lon, "longitude deviation [deg]"));
    box.data.push_back(line_trace(epoch, lat, "latitude [deg]", {{"yaxis", "y2"}}));
    box.layout = {{"title", name + ": longitude deviation and latitude"},
                  {"height", 520},
                  {"grid", {{"rows", 2}, {"columns", 1}, {"pattern", "coupled"}}},
                  {"yaxis", {{"title", "longitude deviation [deg]"}}},
                  {"yaxis2", {{"title", "latitude [deg]"}}},
                  {"hovermode", "x unified"},
                  {"shapes", json::array()}};
    if (sc && sc->slot && *sc->slot < scenario->slots.size()) {
      const auto& slot = scenario->slots[*sc->slot].slot;
      const double wl = slot.longitude_half_width / constants::deg, wb = slot.latitude_half_width / constants::deg;
      for (double s : {-1.0, 1.0}) {
        box.layout["shapes"].push_back(horizontal_line(s * wl, "y"));
        box.layout["shapes"].push_back(horizontal_line(s * wb, "y2"));
      }
      json ox = json::array(), oy = json::array();
      for (std::size_t k = 0; k < epoch.size(); ++k)
        if (std::abs(lon[k].get<double>()) > wl || std::abs(lat[k].get<double>()) > wb) ox.push_back(epoch[k]), oy.push_back(lon[k]);
      if (!ox.empty())
        box.data.push_back({{"x", ox}, {"y", oy}, {"name", "outside the box"}, {"type", "scatter"}, {"mode", "markers"},
                            {"marker", {{"color", "red"}, {"size", 4}}}});
    } else {
      page.body += "<p class=\"note\">The box is not drawn: the run's scenario cannot be read.</p>\n";
    }

    // ΔV per burn and cumulative ΔV by purpose.
    const json start = texts(maneuvers, mv, "start_utc", maneuvers_path);
    const json dv = numbers(maneuvers, mv, "dv_mps", maneuvers_path);
    const json duration = numbers(maneuvers, mv, "duration_s", maneuvers_path);
    const json purpose = texts(maneuvers, mv, "purpose", maneuvers_path);
    const json thruster = texts(maneuvers, mv, "thruster", maneuvers_path);
    Plot dvp{fmt::format("dv-{}", id)};
    std::vector<std::string> purposes, thrusters;
    for (const auto& p : purpose)
      if (std::find(purposes.begin(), purposes.end(), p.get<std::string>()) == purposes.end()) purposes.push_back(p);
    for (const auto& t : thruster)
      if (std::find(thrusters.begin(), thrusters.end(), t.get<std::string>()) == thrusters.end()) thrusters.push_back(t);
    for (const auto& p : purposes) {
      json x = json::array(), y = json::array(), cumulative = json::array();
      double sum = 0.0;
      for (std::size_t k = 0; k < purpose.size(); ++k)
        if (purpose[k] == p) x.push_back(start[k]), y.push_back(dv[k]), cumulative.push_back(sum += dv[k].get<double>());
      dvp.data.push_back({{"x", x}, {"y", y}, {"name", "ΔV " + p + " [m/s]"}, {"type", "bar"}});
      dvp.data.push_back(line_trace(x, cumulative, "cumulative " + p + " [m/s]",
                                    {{"line", {{"shape", "hv"}, {"width", 1}}}, {"yaxis", "y2"}}));
    }
    dvp.layout = {{"title", name + ": ΔV per burn and cumulative ΔV by purpose"},
                  {"height", 420},
                  {"barmode", "group"},
                  {"yaxis", {{"title", "ΔV per burn [m/s]"}}},
                  {"yaxis2", {{"title", "cumulative ΔV [m/s]"}, {"overlaying", "y"}, {"side", "right"}}}};

    // Thruster on-times: one bar per burn from its start over its duration (ms on the date axis),
    // outlined so that a seconds-long chemical burn stays visible on a months-long axis.
    Plot on{fmt::format("ontime-{}", id)};
    for (const auto& t : thrusters) {
      json y = json::array(), x = json::array(), base = json::array(), text = json::array();
      for (std::size_t k = 0; k < thruster.size(); ++k)
        if (thruster[k] == t) {
          y.push_back(t);
          x.push_back(duration[k].get<double>() * 1e3);
          base.push_back(start[k]);
          text.push_back(fmt::format("{} s, {} m/s, {}", duration[k].get<double>(), dv[k].get<double>(),
                                     purpose[k].get<std::string>()));
        }
      on.data.push_back({{"x", x},           {"y", y},          {"base", base},     {"text", text},
                         {"name", t},        {"type", "bar"},   {"orientation", "h"},
                         {"hovertemplate", "%{base}<br>%{text}"}, {"textposition", "none"},
                         {"marker", {{"line", {{"width", 2}}}}}});
    }
    on.layout = {{"title", name + ": thruster on-times"},
                 {"height", 160 + 40 * std::max<std::size_t>(thrusters.size(), 1)},
                 {"xaxis", {{"type", "date"}}},
                 {"yaxis", {{"title", "thruster"}}},
                 {"showlegend", false}};

    // Eccentricity and inclination vector paths (osculating, relative to the slot) with the windows.
    std::vector<Window> ew, iw;
    if (sc) run_windows(*sc, *scenario, ew, iw);
    Plot ep{fmt::format("e-{}", id)}, ip{fmt::format("i-{}", id)};
    ep.data.push_back(line_trace(ex, ey, "e vector (osculating)", {{"text", epoch}}));
    ip.data.push_back(line_trace(ix, iy, "i vector (osculating) [rad]", {{"text", epoch}}));
    for (const auto& w : ew) ep.data.push_back(circle_trace(w.name.empty() ? "e window" : w.name, w.cx, w.cy, w.r));
    for (const auto& w : iw) ip.data.push_back(circle_trace(w.name, w.cx, w.cy, w.r));
    for (auto& t : ep.data) if (t["name"] == "e window") t["showlegend"] = false;
    ep.layout = vector_path_layout(name + ": eccentricity vector", "e_x", "e_y");
    ip.layout = vector_path_layout(name + ": inclination vector", "i_x [rad]", "i_y [rad]");
    page.body += plot_div(box) + plot_div(dvp) + plot_div(on) + plot_div(ep) + plot_div(ip);
    page.plots.push_back(std::move(box));
    page.plots.push_back(std::move(dvp));
    page.plots.push_back(std::move(on));
    page.plots.push_back(std::move(ep));
    page.plots.push_back(std::move(ip));

    // A follower's e and i relative to its leader, with the windows of de Bruijn 2017 Problem 5.1.
    if (sc && sc->follow && ei_by_epoch.count(sc->follow->leader)) {
      const auto& leader = ei_by_epoch.at(sc->follow->leader);
      const auto& fw = *sc->follow;
      json dex = json::array(), dey = json::array(), dix = json::array(), diy = json::array(), when = json::array();
      for (std::size_t k = 0; k < epoch.size(); ++k) {
        const auto it = leader.find(epoch[k].get<std::string>());
        if (it == leader.end()) continue;
        dex.push_back(ex[k].get<double>() - it->second[0]);
        dey.push_back(ey[k].get<double>() - it->second[1]);
        dix.push_back(ix[k].get<double>() - it->second[2]);
        diy.push_back(iy[k].get<double>() - it->second[3]);
        when.push_back(epoch[k]);
      }
      Plot rel{fmt::format("relative-{}", id)};
      rel.data.push_back(line_trace(dex, dey, "Δe (follower − " + fw.leader + ")", {{"text", when}}));
      rel.data.push_back(line_trace(dix, diy, "Δi (follower − " + fw.leader + ") [rad]", {{"text", when}, {"xaxis", "x2"}, {"yaxis", "y2"}}));
      rel.data.push_back(circle_trace(fmt::format("Δe window, r = {:g}", fw.e_radius), fw.e_nominal.x(), fw.e_nominal.y(), fw.e_radius));
      json iwin = circle_trace(fmt::format("Δi window, r = {:g} rad", fw.i_radius), fw.i_nominal.x(), fw.i_nominal.y(), fw.i_radius);
      iwin["xaxis"] = "x2", iwin["yaxis"] = "y2";
      rel.data.push_back(iwin);
      rel.layout = {{"title", name + ": e and i relative to the leader " + fw.leader + " with the windows (de Bruijn 2017 Problem 5.1)"},
                    {"height", 480},
                    {"grid", {{"rows", 1}, {"columns", 2}, {"pattern", "independent"}}},
                    {"xaxis", {{"title", "Δe_x"}, {"exponentformat", "e"}}},
                    {"yaxis", {{"title", "Δe_y"}, {"exponentformat", "e"}, {"scaleanchor", "x"}}},
                    {"xaxis2", {{"title", "Δi_x [rad]"}, {"exponentformat", "e"}}},
                    {"yaxis2", {{"title", "Δi_y [rad]"}, {"exponentformat", "e"}, {"scaleanchor", "x2"}}}};
      page.body += plot_div(rel);
      page.plots.push_back(std::move(rel));
    }
    page.body += "</section>\n";
  }

}

// ---- avoidance designs (`stationkeep cam design`) ---------------------------------------------------

// The Δv map over the (Δθ1, Δθ2) grid of grid.csv (Dani 2022 §3.3: the start before and the return
// after TCA, in degrees of the orbit), points that miss the Pc constraint shown apart, the chosen
// manoeuvre of summary.json marked, and the chosen manoeuvre's acceleration profile (thrust.csv).
void add_cam_report(const std::string& dir, const json& summary, Page& page) {
  namespace fs = std::filesystem;
  const std::string grid_path = (fs::path(dir) / "grid.csv").string();
  const std::string thrust_path = (fs::path(dir) / "thrust.csv").string();
  const CsvTable grid = read_csv(grid_path);
  const CsvTable thrust = read_csv(thrust_path);
  // grid.csv and thrust.csv have no satellite column: every row is in one group, keyed by its first field.
  auto all_rows = [](const CsvTable& t) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& s : t.satellites)
      for (const auto& r : t.rows_by_satellite.at(s)) rows.push_back(r);
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return std::stoi(a.back()) < std::stoi(b.back()); });
    return rows;
  };
  const auto g = all_rows(grid), th = all_rows(thrust);
  const json d1 = numbers(grid, g, "dtheta1_deg", grid_path), d2 = numbers(grid, g, "dtheta2_deg", grid_path);
  const json dv = numbers(grid, g, "dv_mps", grid_path), met = numbers(grid, g, "constraint_met", grid_path);
  const json smd = numbers(grid, g, "smd_tca", grid_path);
  std::vector<double> xs, ys;
  for (const auto& v : d1) xs.push_back(v);
  for (const auto& v : d2) ys.push_back(v);
  std::sort(xs.begin(), xs.end()), xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(ys.begin(), ys.end()), ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  json z = json::array();
  for (std::size_t r = 0; r < ys.size(); ++r) z.push_back(json::array());
  for (auto& row : z)
    for (std::size_t c = 0; c < xs.size(); ++c) row.push_back(nullptr);
  json mx = json::array(), my = json::array();
  for (std::size_t k = 0; k < d1.size(); ++k) {
    const std::size_t c = std::lower_bound(xs.begin(), xs.end(), d1[k].get<double>()) - xs.begin();
    const std::size_t r = std::lower_bound(ys.begin(), ys.end(), d2[k].get<double>()) - ys.begin();
    if (met[k].get<double>() != 0.0) z[r][c] = dv[k];
    else mx.push_back(d1[k]), my.push_back(d2[k]);
  }
  Plot map{"cam-dv-map"};
  map.data.push_back({{"x", xs}, {"y", ys}, {"z", z}, {"type", "heatmap"}, {"name", "Δv [m/s]"},
                      {"colorscale", "Viridis"}, {"colorbar", {{"title", "Δv [m/s]"}}},
                      {"hovertemplate", "Δθ1 %{x}°, Δθ2 %{y}°: %{z} m/s<extra></extra>"}});
  if (!mx.empty())
    map.data.push_back({{"x", mx}, {"y", my}, {"name", "Pc constraint not met"}, {"type", "scatter"}, {"mode", "markers"},
                        {"marker", {{"symbol", "x"}, {"color", "grey"}, {"size", 8}}}});
  map.data.push_back({{"x", {summary.value("dtheta1_deg", 0.0)}},
                      {"y", {summary.value("dtheta2_deg", 0.0)}},
                      {"name", fmt::format("chosen: {:.4g} m/s", summary.value("dv_total_mps", 0.0))},
                      {"type", "scatter"},
                      {"mode", "markers"},
                      {"marker", {{"symbol", "star"}, {"color", "red"}, {"size", 16}, {"line", {{"width", 1}, {"color", "white"}}}}}});
  map.layout = {{"title", "Δv over the (Δθ1 before TCA, Δθ2 after TCA) grid (Dani 2022 §3.3); star: the chosen manoeuvre"},
                {"height", 520},
                {"xaxis", {{"title", "Δθ1, start before TCA [deg]"}}},
                {"yaxis", {{"title", "Δθ2, return after TCA [deg]"}}},
                {"legend", {{"orientation", "h"}, {"y", -0.2}}}};

  Plot profile{"cam-thrust"};
  const json t = numbers(thrust, th, "t_from_tca_s", thrust_path);
  for (const auto& [col, label] : std::vector<std::pair<std::string, std::string>>{
           {"ar_mps2", "a_R"}, {"at_mps2", "a_T"}, {"an_mps2", "a_N"}, {"a_norm_mps2", "|a|"}})
    profile.data.push_back(line_trace(t, numbers(thrust, th, col, thrust_path), label + " [m/s²]"));
  profile.layout = {{"title", "the chosen manoeuvre's acceleration (RTN) against time from TCA (thrust.csv)"},
                    {"height", 420},
                    {"xaxis", {{"title", "time from TCA [s]"}}},
                    {"yaxis", {{"title", "acceleration [m/s²]"}, {"exponentformat", "e"}}},
                    {"shapes", json::array()}};
  if (summary.contains("a_max_mps2") && summary["a_max_mps2"].is_number())
    profile.layout["shapes"].push_back(horizontal_line(summary["a_max_mps2"].get<double>()));

  page.title = "stationkeep avoidance design: " + summary.value("source", std::string("?"));
  page.intro = fmt::format("<p>From summary.json, grid.csv and thrust.csv of {}.</p>\n", html_escape(dir));
  page.body += "<table class=\"summary\">\n";
  page.body += table_row("method", summary.value("method", ""));
  page.body += table_row("TCA before [UTC]", summary.value("tca_utc_before", ""));
  page.body += table_row("TCA after [UTC]", summary.value("tca_utc_after", ""));
  page.body += table_row("Pc before (Chan)", number_or_dash(summary, "pc_before", "{:.4e}"));
  page.body += table_row("Pc after (Chan)", number_or_dash(summary, "pc_after", "{:.4e}"));
  page.body += table_row("Pc limit", number_or_dash(summary, "pc_limit", "{:.4e}"));
  page.body += table_row("squared Mahalanobis distance before → after",
                         number_or_dash(summary, "smd_before", "{:.4f}") + " → " + number_or_dash(summary, "smd_after", "{:.4f}"));
  page.body += table_row("Δv [m/s]", number_or_dash(summary, "dv_total_mps", "{:.5f}"));
  page.body += table_row("Δθ1, Δθ2 [deg]",
                         number_or_dash(summary, "dtheta1_deg", "{:g}") + ", " + number_or_dash(summary, "dtheta2_deg", "{:g}"));
  page.body += table_row("manoeuvre [UTC]", summary.value("maneuver_start_utc", "") + " to " + summary.value("maneuver_end_utc", ""));
  page.body += table_row("peak acceleration [m/s²]", number_or_dash(summary, "peak_acceleration_mps2", "{:.4e}"));
  page.body += table_row("a_max [m/s²]", number_or_dash(summary, "a_max_mps2", "{:.4e}"));
  page.body += "</table>\n" + plot_div(map) + plot_div(profile);
  page.plots.push_back(std::move(map));
  page.plots.push_back(std::move(profile));
}

// ---- conjunctions (`stationkeep conjunction assess --report`) ---------------------------------------

// The encounter plane of one assessment (Dani 2022 §2.4): the secondary at the origin with the
// hard-body circle, the miss vector b to the primary, the combined covariance's 1σ and 3σ ellipses
// about b; and Pc by method.
void add_conjunction(const conjunction::Assessment& a, std::size_t id, Page& page) {
  const conjunction::Encounter2D& e = a.encounter;
  Plot plane{fmt::format("encounter-{}", id)};
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(e.covariance);
  for (double k : {1.0, 3.0}) {
    json x = json::array(), y = json::array();
    for (int j = 0; j <= 180; ++j) {
      const double t = 2.0 * constants::pi * j / 180.0;
      const Eigen::Vector2d u(std::sqrt(std::max(eig.eigenvalues()(0), 0.0)) * std::cos(t),
                    std::sqrt(std::max(eig.eigenvalues()(1), 0.0)) * std::sin(t));
      const Eigen::Vector2d p = e.miss + k * eig.eigenvectors() * u;
      x.push_back(p(0)), y.push_back(p(1));
    }
    plane.data.push_back(line_trace(x, y, fmt::format("{:g}σ combined covariance", k), {{"line", {{"width", 1}}}}));
  }
  plane.data.push_back(circle_trace(fmt::format("hard-body circle, {:g} m", e.hard_body_radius), 0.0, 0.0,
                                    e.hard_body_radius, "solid"));
  plane.data.push_back({{"x", {0.0, e.miss(0)}}, {"y", {0.0, e.miss(1)}}, {"name", fmt::format("miss vector, {:.1f} m", e.miss.norm())},
                        {"type", "scatter"}, {"mode", "lines+markers"}, {"marker", {{"size", 6}}}, {"line", {{"color", "black"}}}});
  plane.layout = {{"title", a.primary + " vs " + a.secondary + ": encounter plane at TCA " + a.tca},
                  {"height", 560},
                  {"xaxis", {{"title", "ξ [m]"}}},
                  {"yaxis", {{"title", "ζ [m]"}, {"scaleanchor", "x"}}},
                  {"hovermode", "closest"}};
  Plot pc{fmt::format("pc-{}", id)};
  json names = json::array(), values = json::array();
  for (const auto& [method, value] : a.pc) names.push_back(method), values.push_back(value);
  pc.data.push_back({{"x", names}, {"y", values}, {"type", "bar"}, {"name", "Pc"}, {"text", values},
                     {"texttemplate", "%{y:.3e}"}, {"textposition", "outside"}});
  if (a.monte_carlo)
    pc.data.push_back({{"x", {"montecarlo"}}, {"y", {0.5 * (a.monte_carlo->lower + a.monte_carlo->upper)}}, {"type", "scatter"},
                       {"mode", "markers"}, {"name", "Monte Carlo 95 % interval"},
                       {"error_y", {{"type", "data"}, {"symmetric", false},
                                    {"array", {0.5 * (a.monte_carlo->upper - a.monte_carlo->lower)}},
                                    {"arrayminus", {0.5 * (a.monte_carlo->upper - a.monte_carlo->lower)}}}}});
  pc.layout = {{"title", "collision probability by method"}, {"height", 420}, {"yaxis", {{"title", "Pc"}, {"type", "log"}, {"exponentformat", "e"}}}};
  page.body += fmt::format("<section><h2>{} vs {}</h2>\n<table class=\"summary\">\n", html_escape(a.primary), html_escape(a.secondary));
  page.body += table_row("file", a.source) + table_row("TCA", a.tca) +
               table_row("miss distance [m]", fmt::format("{:.3f}", a.miss_distance_m)) +
               table_row("relative speed [m/s]", fmt::format("{:.3f}", a.relative_speed_mps)) +
               table_row("squared Mahalanobis distance", fmt::format("{:.6g}", a.mahalanobis_sq)) +
               table_row("hard-body radius [m]", fmt::format("{:.3f} ({})", a.hard_body_radius_m, a.hard_body_radius_source));
  for (const auto& [method, value] : a.pc) page.body += table_row("Pc " + method, fmt::format("{:.6e}", value));
  if (a.cdm_pc) page.body += table_row("Pc in the message", fmt::format("{:.6e} ({})", *a.cdm_pc, a.cdm_pc_method));
  page.body += "</table>\n";
  for (const auto& w : a.warnings) page.body += "<p class=\"note\">warning: " + html_escape(w) + "</p>\n";
  page.body += plot_div(plane) + plot_div(pc) + "</section>\n";
  page.plots.push_back(std::move(plane));
  page.plots.push_back(std::move(pc));
}

}  // namespace

std::string html_escape(std::string_view s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string report_page_html(const std::string& title, const std::string& intro_html, const std::string& body_html,
                             const std::string& plots_json, const std::string& plotly_js) {
  std::string js = plotly_js;
  // The library's text goes inside a <script> element: a literal "</script" in it would end it.
  for (std::size_t p = js.find("</script"); p != std::string::npos; p = js.find("</script", p + 2)) js.replace(p, 2, "<\\/");
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n"
      "<style>body{{font-family:sans-serif;margin:2em}} table.summary th{{text-align:left;padding-right:2em}}"
      " table.summary td{{text-align:right;padding-right:1em}} .plot{{width:100%}} .note{{color:#555}}"
      " #plotted{{display:none}}</style>\n"
      "<script>\n{1}\n</script>\n</head>\n<body>\n<h1>{0}</h1>\n{2}{3}"
      "<script>\nconst PLOTS = {4};\n{5}</script>\n</body>\n</html>\n",
      html_escape(title), js, intro_html, body_html, script_json(plots_json), page_script);
}

std::string report_html(const std::string& dir, const std::string& plotly_js, const ReportOptions& options) {
  const std::string summary_path = (std::filesystem::path(dir) / "summary.json").string();
  const json summary = read_summary(summary_path);
  if (!summary.is_object()) throw InputError(summary_path, 0, "", "not a JSON object: not a stationkeep summary.json");
  Page page;
  // The kind of results from the directory's summary.json: a cam design writes grid_points.
  if (summary.contains("grid_points")) add_cam_report(dir, summary, page);
  else add_run_report(dir, summary, options, page);
  return render(page, plotly_js);
}

std::string conjunction_report_html(const std::vector<conjunction::Assessment>& assessments, const std::string& plotly_js) {
  Page page;
  page.title = "stationkeep conjunction assessment";
  page.intro = fmt::format("<p>{} conjunction(s), assessed by <code>stationkeep conjunction assess</code>.</p>\n", assessments.size());
  for (std::size_t i = 0; i < assessments.size(); ++i) add_conjunction(assessments[i], i, page);
  return render(page, plotly_js);
}

std::string read_plotly_js(const std::string& plotly_js_path) {
  return read_text_file(plotly_js_path, max_plotly_js, "plotly.js (Debian python3-plotly)");
}

std::string write_report_with(const std::string& dir, const std::string& plotly_js, const ReportOptions& options) {
  const std::string html = report_html(dir, plotly_js, options);
  const std::string path = (std::filesystem::path(dir) / "report.html").string();
  write_file_atomically(path, html);
  return path;
}

std::string write_report(const std::string& dir, const std::string& plotly_js_path, const ReportOptions& options) {
  return write_report_with(dir, read_plotly_js(plotly_js_path), options);
}

}  // namespace sk::io
