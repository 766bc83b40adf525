#include "sk/io/geo_scenario.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::io {

namespace {

using constants::deg;

// A TOML table read strictly: every key must be consumed, and values are checked where read.
class StrictTable {
 public:
  StrictTable(const toml::table& table, std::string file, std::string path)
      : table_(table), file_(std::move(file)), path_(std::move(path)) {}

  bool has(std::string_view key) const { return table_.contains(key); }

  double number(std::string_view key) {
    const toml::node& n = node(key);
    if (auto v = n.value<double>(); v && (n.is_floating_point() || n.is_integer())) {
      if (!std::isfinite(*v)) fail(key, n, "must be a finite number");
      return *v;
    }
    fail(key, n, "must be a number");
  }
  double number(std::string_view key, double fallback) {
    return has(key) ? number(key) : (mark(key), fallback);
  }
  // A number in [lo, hi] (closed unless open_low / open_high).
  double bounded(std::string_view key, double fallback, double lo, double hi, bool open_low = false,
                 bool open_high = false) {
    const bool present = has(key);
    const double v = number(key, fallback);
    if (present && ((open_low ? v <= lo : v < lo) || (open_high ? v >= hi : v > hi))) {
      std::ostringstream msg;
      msg << "value " << v << " outside " << (open_low ? "(" : "[") << lo << ", " << hi
          << (open_high ? ")" : "]");
      fail(key, node(key), msg.str());
    }
    return v;
  }
  std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi) {
    if (!has(key)) {
      mark(key);
      return fallback;
    }
    const toml::node& n = node(key);
    auto v = n.value_exact<std::int64_t>();
    if (!v) fail(key, n, "must be an integer");
    if (*v < lo || *v > hi)
      fail(key, n, "value " + std::to_string(*v) + " outside [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
    return *v;
  }
  bool boolean(std::string_view key, bool fallback) {
    if (!has(key)) {
      mark(key);
      return fallback;
    }
    const toml::node& n = node(key);
    auto v = n.value_exact<bool>();
    if (!v) fail(key, n, "must be true or false");
    return *v;
  }
  std::string string(std::string_view key) {
    const toml::node& n = node(key);
    auto v = n.value_exact<std::string>();
    if (!v) fail(key, n, "must be a string");
    return *v;
  }
  std::string string(std::string_view key, std::string fallback) {
    return has(key) ? string(key) : (mark(key), fallback);
  }
  const toml::array& array(std::string_view key) {
    const toml::node& n = node(key);
    if (!n.is_array()) fail(key, n, "must be an array");
    return *n.as_array();
  }
  StrictTable table(std::string_view key) {
    const toml::node& n = node(key);
    if (!n.is_table()) fail(key, n, "must be a table");
    return StrictTable(*n.as_table(), file_, qualified(key));
  }
  // An empty table stands in for a missing optional section.
  StrictTable optional_table(std::string_view key) {
    if (!has(key)) {
      static const toml::table empty;
      return StrictTable(empty, file_, qualified(key));
    }
    return table(key);
  }

  // Rejects every key that was not read.
  void finish() const {
    for (const auto& [k, v] : table_) {
      if (!used_.count(std::string(k.str())))
        throw InputError(file_, line_of(v), qualified(k.str()), "unknown key");
    }
  }

  [[noreturn]] void fail(std::string_view key, const toml::node& n, const std::string& msg) const {
    throw InputError(file_, line_of(n), qualified(key), msg);
  }
  [[noreturn]] void fail_key(std::string_view key, const std::string& msg) const {
    throw InputError(file_, line(key), qualified(key), msg);
  }
  [[noreturn]] void fail_missing(std::string_view key) const {
    std::string msg = "required key is missing";
    // A misspelt or wrongly-united key is the usual cause: name the candidates.
    for (const auto& [k, v] : table_) {
      if (!used_.count(std::string(k.str())))
        msg += "; unknown key '" + std::string(k.str()) + "' on line " +
               std::to_string(line_of(v)) + " is not accepted";
    }
    throw InputError(file_, table_line(), qualified(key), msg);
  }
  const std::string& file() const { return file_; }
  std::string qualified(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  static int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }
  int line(std::string_view key) const {
    const toml::node* n = table_.get(key);
    return n ? line_of(*n) : table_line();
  }

 private:
  const toml::node& node(std::string_view key) {
    const toml::node* n = table_.get(key);
    if (!n) fail_missing(key);
    mark(key);
    return *n;
  }
  void mark(std::string_view key) { used_.insert(std::string(key)); }
  int table_line() const { return static_cast<int>(table_.source().begin.line); }

  const toml::table& table_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

Epoch parse_epoch(StrictTable& t, std::string_view key) {
  const std::string text = t.string(key);
  try {
    return Epoch::parse(text, TimeScale::UTC);
  } catch (const Error& e) {
    throw InputError(t.file(), t.line(key), t.qualified(key),
                     "not an ISO-8601 UTC epoch: '" + text + "' (" + e.what() + ")");
  }
}

maneuver::ThrusterLayout parse_thrusters(StrictTable t) {
  const std::string layout = t.string("layout");
  const double thrust = t.bounded("thrust_n", 0.0, 0.0, 1e4, true);
  if (!t.has("thrust_n")) t.fail_missing("thrust_n");
  const double min_on_time = t.bounded("min_on_time_s", 0.0, 0.0, 3600.0);
  const double isp = t.bounded("isp_s", 290.0, 0.0, 1e5, true);
  maneuver::ThrusterLayout out;
  if (layout == "REF") {
    out = maneuver::reference_layout(thrust, min_on_time, isp);
  } else if (layout == "A") {
    out = maneuver::electric_layout_a(thrust, min_on_time, isp);
  } else if (layout == "B") {
    out = maneuver::electric_layout_b(thrust, min_on_time, isp);
  } else if (layout == "canted") {
    if (!t.has("gamma_deg")) t.fail_missing("gamma_deg");
    if (!t.has("beta_deg")) t.fail_missing("beta_deg");
    const double gamma = t.bounded("gamma_deg", 0.0, 0.0, 90.0) * deg;
    const double beta = t.bounded("beta_deg", 0.0, 0.0, 90.0) * deg;
    out = maneuver::canted_layout("canted", gamma, beta, thrust, min_on_time, isp);
  } else {
    t.fail_key("layout",
           "unknown thruster layout '" + layout + "' (expected REF, A, B or canted)");
  }
  if (layout != "canted" && (t.has("gamma_deg") || t.has("beta_deg")))
    throw InputError(t.file(), t.line(t.has("gamma_deg") ? "gamma_deg" : "beta_deg"),
                     t.qualified(t.has("gamma_deg") ? "gamma_deg" : "beta_deg"),
                     "cant angles are only allowed with layout = \"canted\"");
  t.finish();
  return out;
}

maneuver::OperationsSchedule parse_schedule(StrictTable& t) {
  const toml::array& days = t.array("schedule");
  maneuver::OperationsSchedule schedule;
  for (const toml::node& d : days) {
    auto text = d.value_exact<std::string>();
    if (!text) t.fail("schedule", d, "entries must be strings such as \"OD\", \"NS\", \"EW\", \"-\"");
    try {
      schedule.days.push_back(maneuver::parse_day_activity(*text));
    } catch (const InputError& e) {
      t.fail("schedule", d, e.what());
    }
  }
  if (schedule.days.empty()) t.fail("schedule", days, "needs at least one day");
  return schedule;
}

Mat6d parse_covariance(StrictTable& t, std::string_view key) {
  const toml::array& rows = t.array(key);
  if (rows.size() != 6) t.fail(key, rows, "must have 6 rows of 6 numbers (RTN, m and m/s)");
  Mat6d c;
  for (int i = 0; i < 6; ++i) {
    const toml::node& row = rows[static_cast<std::size_t>(i)];
    if (!row.is_array() || row.as_array()->size() != 6)
      t.fail(key, row, "must have 6 rows of 6 numbers (RTN, m and m/s)");
    for (int j = 0; j < 6; ++j) {
      auto v = (*row.as_array())[static_cast<std::size_t>(j)].value<double>();
      if (!v || !std::isfinite(*v)) t.fail(key, row, "entries must be finite numbers");
      c(i, j) = *v;
    }
  }
  if (!(c - c.transpose()).isZero(1e-12 * c.cwiseAbs().maxCoeff()))
    t.fail(key, rows, "covariance must be symmetric");
  Eigen::LLT<Mat6d> llt(c);
  if (llt.info() != Eigen::Success) t.fail(key, rows, "covariance must be positive definite");
  return c;
}

sim::FinalConstraint parse_final(StrictTable& t, std::string_view key, sim::FinalConstraint fallback) {
  if (!t.has(key)) return fallback;
  const std::string v = t.string(key);
  if (v == "free") return sim::FinalConstraint::free;
  if (v == "fixed") return sim::FinalConstraint::fixed;
  if (v == "window") return sim::FinalConstraint::window;
  t.fail_key(key, "unknown final constraint '" + v + "' (free, fixed or window)");
}

// [strategy.convex]: the convex planner of seed-002 §4 (defaults: the SS cases of Table 4.9).
sim::ConvexSettings parse_convex(StrictTable& t) {
  sim::ConvexSettings c;
  const std::string mode = t.string("mode", "cycle");
  if (mode == "cycle") {
    c.mode = sim::ConvexMode::cycle;
  } else if (mode == "receding") {
    c.mode = sim::ConvexMode::receding;
  } else if (mode == "split") {
    c.mode = sim::ConvexMode::split;
  } else {
    t.fail_key("mode", "unknown mode '" + mode + "' (cycle, receding or split)");
  }
  c.step = t.bounded("step_s", 1080.0, 0.0, 86400.0, true);
  c.cer = static_cast<int>(t.integer("cer", 10, 1, 10000));
  const std::string elements = t.string("elements", "mean");
  if (elements != "mean" && elements != "osculating")
    t.fail_key("elements", "must be \"mean\" or \"osculating\"");
  c.mean_elements = elements == "mean";
  c.spp = t.boolean("spp", false);
  c.e_tolerance = t.bounded("e_tolerance", 0.0, 0.0, 0.1);
  c.i_tolerance = t.bounded("i_tolerance_rad", 0.0, 0.0, 0.1);
  c.dl_tolerance = t.bounded("dl_tolerance_rad", 4.0e-4, 0.0, 0.1);
  c.dn_window = t.has("dn_min_rad_s") || t.has("dn_max_rad_s");
  if (c.dn_window) {
    if (!t.has("dn_min_rad_s")) t.fail_missing("dn_min_rad_s");
    if (!t.has("dn_max_rad_s")) t.fail_missing("dn_max_rad_s");
    c.dn_min = t.bounded("dn_min_rad_s", 0.0, -1e-5, 1e-5);
    c.dn_max = t.bounded("dn_max_rad_s", 0.0, -1e-5, 1e-5);
    if (!(c.dn_max > c.dn_min)) t.fail_key("dn_max_rad_s", "must be above dn_min_rad_s");
  }
  c.final_e = parse_final(t, "final_e", sim::FinalConstraint::fixed);
  c.final_i = parse_final(t, "final_i", sim::FinalConstraint::fixed);
  c.final_dl = parse_final(t, "final_dl", sim::FinalConstraint::free);
  c.final_e_tolerance = t.bounded("final_e_tolerance", 0.0, 0.0, 0.1);
  c.final_i_tolerance = t.bounded("final_i_tolerance_rad", 0.0, 0.0, 0.1);
  c.final_dl_tolerance = t.bounded("final_dl_tolerance_rad", 0.0, 0.0, 0.1);
  auto need = [&](sim::FinalConstraint f, double tol, const char* key) {
    if (f == sim::FinalConstraint::window && !(tol > 0.0))
      t.fail_key(key, "a final window needs a positive tolerance");
  };
  need(c.final_e, c.final_e_tolerance, "final_e");
  need(c.final_i, c.final_i_tolerance, "final_i");
  need(c.final_dl, c.final_dl_tolerance, "final_dl");
  c.avoid_eclipse_firing = t.boolean("avoid_eclipse_firing", true);
  c.first_day_weight = t.bounded("first_day_weight", 1.0, 0.0, 1.0, true);
  // At least 32 sides: the inscribed polygon then loses at most 0.48 % of a window radius.
  c.polygon_sides = static_cast<int>(t.integer("polygon_sides", 32, 32, 1024));
  c.window_weight = t.bounded("window_weight", 0.1, 0.0, 1e9, true);
  c.target_weight = t.bounded("target_weight", 1e3, 0.0, 1e9, true);
  c.horizon = t.bounded("horizon_days", 1.0, 0.0, 400.0, true) * 86400.0;
  c.replan_interval = t.bounded("replan_hours", 6.0, 0.0, 9600.0, true) * 3600.0;
  return c;
}

}  // namespace

sim::GeoScenario parse_geo_scenario(std::string_view text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw InputError(source_name, static_cast<int>(e.source().begin.line), "",
                     std::string("TOML syntax error: ") + std::string(e.description()));
  }
  sim::GeoScenario s;
  s.source = source_name;
  StrictTable top(root, source_name, "");
  s.name = top.string("name", "geo");

  {
    StrictTable t = top.table("time");
    s.epoch = parse_epoch(t, "epoch");
    if (!t.has("duration_days")) t.fail_missing("duration_days");
    s.duration = t.bounded("duration_days", 0.0, 0.0, 36525.0, true) * 86400.0;
    t.finish();
  }
  {
    StrictTable t = top.table("slot");
    if (!t.has("longitude_deg")) t.fail_missing("longitude_deg");
    s.slot.longitude = t.bounded("longitude_deg", 0.0, -180.0, 360.0) * deg;
    s.slot.longitude_half_width = t.bounded("half_width_longitude_deg", 0.1, 0.0, 10.0, true) * deg;
    s.slot.latitude_half_width = t.bounded("half_width_latitude_deg", 0.1, 0.0, 10.0, true) * deg;
    t.finish();
  }
  {
    // Osculating synchronous elements of seed-002 eq. (2.6); default: the slot centre.
    StrictTable t = top.optional_table("initial_state");
    const std::string frame = t.string("frame", "CIRS");
    if (frame == "CIRS") {
      s.initial_frame = sim::InitialElementFrame::cirs;
    } else if (frame == "EME2000") {
      s.initial_frame = sim::InitialElementFrame::eme2000;
    } else {
      t.fail_key("frame", "unknown frame '" + frame + "' for the initial elements (CIRS or EME2000)");
    }
    const std::string kind = t.string("elements", "osculating");
    if (kind != "osculating" && kind != "mean")
      t.fail_key("elements", "must be \"osculating\" or \"mean\"");
    s.initial_elements_mean = kind == "mean";
    s.initial_e_on_spp_circle = t.boolean("e_on_spp_circle", false);
    if (s.initial_e_on_spp_circle && !s.initial_elements_mean)
      t.fail_key("e_on_spp_circle", "needs elements = \"mean\"");
    if (s.initial_elements_mean && s.initial_frame != sim::InitialElementFrame::cirs)
      t.fail_key("elements", "mean initial elements are given in the CIRS frame");
    s.initial_elements.dn = t.bounded("dn_rad_s", 0.0, -1e-5, 1e-5);
    s.initial_elements.ex = t.bounded("ex", 0.0, -0.1, 0.1);
    s.initial_elements.ey = t.bounded("ey", 0.0, -0.1, 0.1);
    s.initial_elements.ix = t.bounded("ix_rad", 0.0, -0.2, 0.2);
    s.initial_elements.iy = t.bounded("iy_rad", 0.0, -0.2, 0.2);
    s.initial_elements.dL = t.bounded("dL_rad", 0.0, -constants::pi, constants::pi);
    t.finish();
  }
  {
    StrictTable t = top.table("spacecraft");
    if (!t.has("mass_kg")) t.fail_missing("mass_kg");
    s.spacecraft.mass = t.bounded("mass_kg", 0.0, 0.0, 1e5, true);
    s.spacecraft.srp_area = t.bounded("srp_area_m2", 0.0, 0.0, 1e4);
    s.spacecraft.reflectivity = t.bounded("cr", 1.0, 0.0, 2.0);
    s.spacecraft.propellant_mass = t.bounded("propellant_kg", 0.0, 0.0, 1e5);
    if (s.spacecraft.propellant_mass >= s.spacecraft.mass && t.has("propellant_kg"))
      throw InputError(source_name, t.line("propellant_kg"), t.qualified("propellant_kg"),
                       "propellant mass must be below the spacecraft mass");
    s.spacecraft.mass_depletion = t.boolean("mass_depletion", false);
    t.finish();
  }
  s.thrusters = parse_thrusters(top.table("thrusters"));
  {
    StrictTable t = top.table("strategy");
    s.planner = t.string("planner", "conventional");
    if (s.planner != "conventional" && s.planner != "convex")
      t.fail_key("planner", "unknown planner '" + s.planner + "' (conventional or convex)");
    s.schedule = parse_schedule(t);
    s.conventional.spp_radius = t.bounded("spp_radius", 2.0e-4, 0.0, 1e-2);
    s.conventional.ew_cycle_duration = t.bounded("ew_cycle_days", 7.0, 0.5, 60.0) * 86400.0;
    s.conventional.ns_target_delay = t.bounded("ns_target_delay_days", 1.0, 0.0, 60.0) * 86400.0;
    s.conventional.use_south_thruster = t.boolean("use_south_thruster", false);
    const std::string mean = t.string("mean_elements", "luni_solar_filtered");
    if (mean == "luni_solar_filtered") {
      s.mean_elements = sim::MeanElementModel::luni_solar_filtered;
    } else if (mean == "daily_average") {
      s.mean_elements = sim::MeanElementModel::daily_average;
    } else {
      t.fail_key("mean_elements", "unknown mean-element model '" + mean +
                                      "' (luni_solar_filtered or daily_average)");
    }
    if (s.planner == "convex") {
      StrictTable c = t.optional_table("convex");
      s.convex = parse_convex(c);
      c.finish();
    }
    t.finish();
    if (s.thrusters.name != "REF" && (s.planner == "conventional" || s.convex.mode == sim::ConvexMode::split))
      throw InputError(source_name, t.line("planner"), "strategy.planner",
                       "the conventional planner (and the convex planner in split mode) needs the REF "
                       "thruster layout (N, S, E, W)");
  }
  {
    StrictTable t = top.optional_table("orbit_determination");
    const std::string model = t.string("model", "perfect");
    if (model == "perfect") {
      s.orbit_determination.model = sim::OrbitDeterminationModel::perfect;
    } else if (model == "covariance") {
      s.orbit_determination.model = sim::OrbitDeterminationModel::covariance;
    } else {
      t.fail_key("model",
             "unknown orbit-determination model '" + model + "' (perfect or covariance)");
    }
    s.orbit_determination.covariance_rtn = t.has("covariance_rtn")
                                               ? parse_covariance(t, "covariance_rtn")
                                               : sim::table_2_5_od_covariance();
    s.seed = static_cast<std::uint64_t>(t.integer("seed", 1, 0, INT64_MAX));
    t.finish();
  }
  {
    // Execution and modelling errors of seed-002 §2.8 (none by default).
    StrictTable t = top.optional_table("errors");
    s.errors.thrust_magnitude_sigma = t.bounded("thrust_magnitude_sigma", 0.0, 0.0, 0.5);
    s.errors.thrust_direction_sigma = t.bounded("thrust_direction_sigma_deg", 0.0, 0.0, 10.0) * deg;
    s.errors.srp_scale_bound = t.bounded("srp_scale_bound", 0.0, 0.0, 0.9);
    t.finish();
  }
  {
    StrictTable t = top.optional_table("force_model");
    s.force_model.gravity_degree = static_cast<int>(t.integer("gravity_degree", 10, 0, 70));
    s.force_model.gravity_order =
        static_cast<int>(t.integer("gravity_order", s.force_model.gravity_degree, 0, 70));
    if (s.force_model.gravity_order > s.force_model.gravity_degree)
      throw InputError(source_name, t.line("gravity_order"), t.qualified("gravity_order"),
                       "order cannot exceed degree");
    s.force_model.sun = t.boolean("sun", true);
    s.force_model.moon = t.boolean("moon", true);
    s.force_model.srp = t.boolean("srp", true);
    s.force_model.eclipses = t.boolean("eclipses", true);
    s.force_model.step = t.bounded("step_s", 108.0, 0.0, 3600.0, true);
    t.finish();
  }
  {
    StrictTable t = top.optional_table("output");
    s.output.directory = t.string("directory", "out/" + s.name);
    s.output.timeline_step = t.bounded("timeline_step_s", 3600.0, 0.0, 864000.0, true);
    s.output.ephemeris_step = t.bounded("ephemeris_step_s", 3600.0, 0.0, 864000.0, true);
    t.finish();
  }
  top.finish();
  return s;
}

sim::GeoScenario read_geo_scenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_geo_scenario(text.str(), path);
}

sim::GeoScenario default_geo_scenario() {
  return parse_geo_scenario(default_geo_scenario_text(), "<embedded default scenario>");
}

}  // namespace sk::io
