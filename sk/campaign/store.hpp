// The results store of a campaign (issue #19): one SQLite database per campaign. Tables:
//   campaign(key, value)              what the database belongs to (the campaign's fingerprint, size)
//   parameters(parameter_case, path, value)   every parameter case's overrides (written first)
//   cases(case_index, parameter_case, run, seed, overrides, status, error)   one row per finished case
//   satellite_summary(case_index, satellite_index, …)   the per-satellite figures of summary.json
//   burns(case_index, satellite_index, burn_index, …)   every executed burn (maneuvers.csv)
//   cycles(case_index, satellite_index, cycle, …)       per schedule cycle: planned ΔV, firings, box maxima
//   pairs(case_index, first, second, …)                 fleets: each pair's closest approach
//   timings(case_index, wall_s, cpu_s, worker)          kept apart: the only table that differs
//                                                       between a threaded and an MPI run
// Each finished case is written in one transaction, so an interrupted campaign (SIGINT, SIGKILL, a
// power cut) keeps every finished case and loses none half-written; resuming runs only the cases
// without a row in `cases`. Doubles are stored as SQLite REALs (IEEE 754 binary64, exact).
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <string>

#include "sk/campaign/campaign.hpp"
#include "sk/sim/results.hpp"

struct sqlite3;  // <sqlite3.h>, kept out of this header

namespace sk::campaign {

// What one case produced: its results (without ephemeris) or the error that stopped it.
struct CaseOutcome {
  std::optional<sim::RunResults> results;
  std::string error;        // empty when the run finished
  double wall_time = 0.0;   // s
  double cpu_time = 0.0;    // s, of the thread (or process) that ran it
  std::string worker;       // "thread 1", "rank 3", ...
};

class Store {
 public:
  enum class Mode { create, resume, read };
  // create: a new database at `path` (refused when the file exists); resume: an existing database
  // of the same campaign (fingerprint checked); read: any campaign database (summarize).
  // Throws InputError naming the file for a file that is not a campaign database or belongs to
  // another campaign.
  Store(const std::string& path, Mode mode, const Campaign* campaign = nullptr);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  const std::string& path() const { return path_; }
  std::set<std::uint64_t> finished_cases() const;
  std::string metadata(const std::string& key) const;  // the campaign table's value ("" when absent)
  // Writes one finished case in one transaction. `scenario` is the case's scenario (cycle lengths).
  void write(const CampaignCase& c, const sim::Scenario& scenario, const CaseOutcome& outcome);

  ::sqlite3* handle() const { return db_; }

 private:
  void exec(const std::string& sql) const;
  void use_write_ahead_log();
  std::string path_;
  ::sqlite3* db_ = nullptr;
};

}  // namespace sk::campaign
