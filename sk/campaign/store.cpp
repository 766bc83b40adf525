#include "sk/campaign/store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/sim/scenario.hpp"

namespace sk::campaign {

namespace {

constexpr const char* format_name = "stationkeep campaign database 1";

const char* const schema = R"(
CREATE TABLE campaign (key TEXT PRIMARY KEY, value TEXT NOT NULL) STRICT;
CREATE TABLE parameters (parameter_case INTEGER NOT NULL, path TEXT NOT NULL, value TEXT NOT NULL,
  PRIMARY KEY (parameter_case, path)) STRICT;
CREATE TABLE cases (case_index INTEGER PRIMARY KEY, parameter_case INTEGER NOT NULL, run INTEGER NOT NULL,
  seed INTEGER NOT NULL, overrides TEXT NOT NULL, status TEXT NOT NULL, error TEXT NOT NULL) STRICT;
CREATE TABLE satellite_summary (case_index INTEGER NOT NULL, satellite_index INTEGER NOT NULL,
  satellite TEXT NOT NULL, planner TEXT NOT NULL,
  dv_total_mps REAL, dv_ns_mps REAL, dv_ew_mps REAL, dv_cam_mps REAL,
  firings_total INTEGER, firings_ns INTEGER, firings_ew INTEGER, firings_cam INTEGER, firings_dropped INTEGER,
  propellant_kg REAL, max_abs_longitude_offset_deg REAL, max_abs_latitude_deg REAL, time_outside_box_s REAL,
  plans INTEGER, final_mass_kg REAL, srp_scale REAL, warnings TEXT NOT NULL,
  PRIMARY KEY (case_index, satellite_index)) STRICT;
CREATE TABLE burns (case_index INTEGER NOT NULL, satellite_index INTEGER NOT NULL, burn_index INTEGER NOT NULL,
  thruster TEXT NOT NULL, purpose TEXT NOT NULL, start_utc TEXT NOT NULL, start_s REAL NOT NULL,
  duration_s REAL NOT NULL, thrust_n REAL NOT NULL, isp_s REAL NOT NULL, delta_v_mps REAL NOT NULL,
  PRIMARY KEY (case_index, satellite_index, burn_index)) STRICT;
CREATE TABLE cycles (case_index INTEGER NOT NULL, satellite_index INTEGER NOT NULL, cycle INTEGER NOT NULL,
  start_utc TEXT NOT NULL, planned_dv_mps REAL NOT NULL, firings INTEGER NOT NULL,
  max_abs_longitude_offset_deg REAL NOT NULL, max_abs_latitude_deg REAL NOT NULL,
  PRIMARY KEY (case_index, satellite_index, cycle)) STRICT;
CREATE TABLE pairs (case_index INTEGER NOT NULL, first TEXT NOT NULL, second TEXT NOT NULL,
  min_distance_m REAL NOT NULL, min_radial_normal_distance_m REAL NOT NULL,
  PRIMARY KEY (case_index, first, second)) STRICT;
CREATE TABLE timings (case_index INTEGER PRIMARY KEY, wall_s REAL NOT NULL, cpu_s REAL NOT NULL,
  worker TEXT NOT NULL) STRICT;
)";

// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& file) : db_(db), file_(file) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) fail();
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int i, double v) { return check(sqlite3_bind_double(s_, i, v)); }
  Statement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(s_, i, v)); }
  Statement& bind(int i, int v) { return check(sqlite3_bind_int64(s_, i, v)); }
  Statement& bind(int i, std::uint64_t v) { return check(sqlite3_bind_int64(s_, i, static_cast<std::int64_t>(v))); }
  Statement& bind(int i, const std::string& v) {
    return check(sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  void run() {
    if (sqlite3_step(s_) != SQLITE_DONE) fail();
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  bool next() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail();
    return false;
  }
  std::int64_t integer(int i) const { return sqlite3_column_int64(s_, i); }
  std::string text(int i) const {
    const unsigned char* t = sqlite3_column_text(s_, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) fail();
    return *this;
  }
  [[noreturn]] void fail() const { throw Error(std::string("SQLite: ") + sqlite3_errmsg(db_)); }
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
  std::string file_;
};

double deg(double rad) { return rad / constants::deg; }

}  // namespace

void Store::exec(const std::string& sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string m = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw InputError(path_, 0, "", "not a usable campaign database (SQLite: " + m + ")");
  }
}

Store::Store(const std::string& path, Mode mode, const Campaign* campaign) : path_(path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (mode == Mode::create && exists)
    throw InputError(path, 0, "", "the campaign database exists already: give --resume to run the cases it lacks, "
                                  "or remove it to start again");
  if (mode != Mode::create && !exists) throw InputError(path, 0, "", "no campaign database here");
  if (mode != Mode::create && !fs::is_regular_file(path, ec)) throw InputError(path, 0, "", "not a regular file");
  const int flags = mode == Mode::read ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK) {
    const std::string m = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(path, 0, "", "cannot open the campaign database (SQLite: " + m + ")");
  }
  try {
    // Another process writing the same file waits up to 10 s for its transaction, not for ever.
    sqlite3_busy_timeout(db_, 10000);
    if (mode == Mode::create) {
      if (!campaign) throw InternalError("Store: creating a database needs its campaign");
      use_write_ahead_log();
      exec("BEGIN IMMEDIATE");
      exec(schema);
      Statement meta(db_, "INSERT INTO campaign VALUES (?, ?)", path_);
      const std::pair<const char*, std::string> rows[] = {
          {"format", format_name},
          {"name", campaign->name},
          {"campaign_file", campaign->file},
          {"scenario", campaign->scenario_file.empty() ? "<embedded default scenario>" : campaign->scenario_file},
          {"fingerprint", campaign->fingerprint()},
          {"runs", std::to_string(campaign->runs)},
          {"parameter_cases", std::to_string(campaign->parameter_cases())},
          {"cases", std::to_string(campaign->cases())}};
      for (const auto& [k, v] : rows) meta.bind(1, std::string(k)).bind(2, v).run();
      Statement par(db_, "INSERT INTO parameters VALUES (?, ?, ?)", path_);
      for (std::uint64_t p = 0; p < campaign->parameter_cases(); ++p)
        for (const auto& o : campaign->expand(p * campaign->runs).overrides)
          par.bind(1, p).bind(2, o.path).bind(3, to_text(o.value)).run();
      exec("COMMIT");
      return;
    }
    // The integrity check also reads every page: a truncated or overwritten file is refused here.
    {
      Statement check(db_, "PRAGMA quick_check", path_);
      if (!check.next() || check.text(0) != "ok")
        throw InputError(path, 0, "", "the campaign database is damaged (SQLite quick_check: " + check.text(0) + ")");
    }
    if (metadata("format") != format_name)
      throw InputError(path, 0, "", "not a stationkeep campaign database (no format entry '" +
                                        std::string(format_name) + "')");
    if (mode == Mode::resume) {
      if (!campaign) throw InternalError("Store: resuming needs the campaign");
      if (metadata("fingerprint") != campaign->fingerprint())
        throw InputError(path, 0, "", "the database belongs to another campaign (or the campaign or its scenario "
                                      "changed since): its cases would not match; use a new output directory");
      use_write_ahead_log();
    }
  } catch (const sk::InputError&) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  } catch (const sk::Error& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(path, 0, "", std::string("not a usable campaign database (") + e.what() + ")");
  }
}

// Write-ahead log, synced at checkpoints rather than at every commit: a case's transaction then
// costs its CPU time (≈ 2 ms for a year of burns and hourly samples) instead of two fsyncs
// (≈ 23 ms on this machine's disk: bench_campaign CampaignStoreWrite), which matters for rank 0
// of a many-rank campaign. A killed process (SIGINT, SIGKILL) still loses no committed case; a
// power cut or OS crash may roll back the last few, never leave a half-written one — `--resume`
// reruns them (SQLite's documented guarantee for WAL with synchronous=NORMAL).
void Store::use_write_ahead_log() {
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=NORMAL");
}

Store::~Store() { sqlite3_close(db_); }

std::string Store::metadata(const std::string& key) const {
  try {
    Statement s(db_, "SELECT value FROM campaign WHERE key = ?", path_);
    s.bind(1, key);
    return s.next() ? s.text(0) : "";
  } catch (const Error&) {
    return "";
  }
}

std::set<std::uint64_t> Store::finished_cases() const {
  std::set<std::uint64_t> out;
  Statement s(db_, "SELECT case_index FROM cases", path_);
  while (s.next()) out.insert(static_cast<std::uint64_t>(s.integer(0)));
  return out;
}

void Store::write(const CampaignCase& c, const sim::Scenario& scenario, const CaseOutcome& outcome) {
  exec("BEGIN IMMEDIATE");
  try {
    Statement cs(db_, "INSERT INTO cases VALUES (?, ?, ?, ?, ?, ?, ?)", path_);
    cs.bind(1, c.index).bind(2, c.parameter_case).bind(3, c.run).bind(4, scenario.seed).bind(5, describe(c.overrides));
    cs.bind(6, std::string(outcome.results ? "done" : "failed")).bind(7, outcome.error).run();
    Statement ts(db_, "INSERT INTO timings VALUES (?, ?, ?, ?)", path_);
    ts.bind(1, c.index).bind(2, outcome.wall_time).bind(3, outcome.cpu_time).bind(4, outcome.worker).run();
    if (outcome.results) {
      const sim::RunResults& r = *outcome.results;
      Statement ss(db_, "INSERT INTO satellite_summary VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)", path_);
      Statement bs(db_, "INSERT INTO burns VALUES (?,?,?,?,?,?,?,?,?,?,?)", path_);
      Statement ys(db_, "INSERT INTO cycles VALUES (?,?,?,?,?,?,?,?)", path_);
      for (std::size_t i = 0; i < r.satellites.size(); ++i) {
        const sim::SatelliteResults& s = r.satellites[i];
        const auto& m = s.metrics;
        std::string warnings;
        for (const auto& w : s.warnings) warnings += (warnings.empty() ? "" : "\n") + w;
        int col = 0;
        auto put = [&](auto v) { ss.bind(++col, v); };
        put(c.index);
        put(static_cast<std::int64_t>(i));
        put(s.name);
        put(s.planner);
        for (double v : {m.dv_total, m.dv_ns, m.dv_ew, m.dv_cam}) put(v);
        for (int v : {m.firings_total, m.firings_ns, m.firings_ew, m.firings_cam, m.firings_dropped}) put(v);
        for (double v : {m.propellant_mass, deg(m.max_abs_longitude_offset), deg(m.max_abs_latitude), m.time_outside_box})
          put(v);
        put(s.plans);
        for (double v : {s.final_mass, s.srp_scale}) put(v);
        put(warnings);
        ss.run();
        for (std::size_t b = 0; b < s.burns.size(); ++b) {
          const maneuver::Burn& burn = s.burns[b];
          bs.bind(1, c.index).bind(2, static_cast<std::int64_t>(i)).bind(3, static_cast<std::int64_t>(b));
          bs.bind(4, burn.thruster_name).bind(5, std::string(maneuver::to_string(burn.purpose)));
          bs.bind(6, burn.start.to_iso(TimeScale::UTC, 3)).bind(7, burn.start - r.start).bind(8, burn.duration);
          bs.bind(9, burn.thrust).bind(10, burn.isp).bind(11, burn.delta_v).run();
        }
        // Cycles of the satellite's operations schedule from the run's start: the planned ΔV and the
        // firings whose centre falls in the cycle, and the box maxima of the timeline samples in it
        // (at the scenario's timeline step).
        const std::size_t days = i < scenario.satellites.size() ? scenario.satellites[i].schedule.days.size() : 0;
        if (days == 0) continue;
        const double length = static_cast<double>(days) * 86400.0;
        const auto n = static_cast<std::size_t>(std::ceil((r.end - r.start) / length - 1e-9));
        std::vector<double> dv(n, 0.0), lon(n, 0.0), lat(n, 0.0);
        std::vector<int> firings(n, 0);
        auto cycle_of = [&](const Epoch& t) {
          const double x = std::floor((t - r.start) / length);
          return static_cast<std::size_t>(std::clamp(x, 0.0, static_cast<double>(n - 1)));
        };
        for (const auto& burn : s.burns) {
          const std::size_t k = cycle_of(burn.centre());
          dv[k] += burn.delta_v;
          ++firings[k];
        }
        for (const auto& t : s.timeline) {
          const std::size_t k = cycle_of(t.epoch);
          lon[k] = std::max(lon[k], std::abs(t.longitude_offset));
          lat[k] = std::max(lat[k], std::abs(t.latitude));
        }
        for (std::size_t k = 0; k < n; ++k) {
          ys.bind(1, c.index).bind(2, static_cast<std::int64_t>(i)).bind(3, static_cast<std::int64_t>(k));
          ys.bind(4, (r.start + static_cast<double>(k) * length).to_iso(TimeScale::UTC, 0)).bind(5, dv[k]);
          ys.bind(6, firings[k]).bind(7, deg(lon[k])).bind(8, deg(lat[k])).run();
        }
      }
      Statement ps(db_, "INSERT INTO pairs VALUES (?,?,?,?,?)", path_);
      for (const auto& p : r.pairs)
        ps.bind(1, c.index).bind(2, p.first).bind(3, p.second).bind(4, p.min_distance).bind(5, p.min_radial_normal_distance).run();
    }
    exec("COMMIT");
  } catch (const Error& e) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw Error(path_ + ": cannot write case " + std::to_string(c.index) + " (" + e.what() + ")");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace sk::campaign
