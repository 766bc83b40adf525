// Running a campaign's cases (issue #19): one case is one closed-loop run (sim::run) of its
// scenario with its Monte Carlo run index; run_cases() spreads cases over a pool of threads, each
// taking the next case as it finishes one (dynamic scheduling: the cases' costs differ by planner
// and layout), and writes each outcome to the store as it arrives. sim::run is safe to call from
// several threads at once (tests/unit/campaign/test_execute.cpp runs cases concurrently and
// serially and compares every figure and burn bit for bit); a case keeps no ephemeris once run.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sk/campaign/campaign.hpp"
#include "sk/campaign/store.hpp"

namespace sk::campaign {

// Runs case `k` (its scenario is built from the campaign). A NumericalError or any other failure
// of the run is caught and returned as the outcome's error: one bad case does not stop a campaign.
// The results keep burns, timeline and metrics; the ephemeris is dropped. With a `keep_directory`
// (`stationkeep campaign --keep-ephemeris`), the case first writes its full results — what
// `stationkeep run` writes, ephemeris.oem included — into keep_directory/case-NNNNNN
// (case_directory_name), whole or not at all; a failure to write them fails the case.
CaseOutcome run_case(const Campaign& campaign, const CampaignCase& k, sim::Scenario* scenario_out = nullptr,
                     const std::string& keep_directory = {});
// "case-000042" for case 42.
std::string case_directory_name(std::uint64_t k);

struct ExecutionProgress {
  std::uint64_t done = 0, failed = 0, total = 0;
  double elapsed = 0.0;  // s
  double eta = 0.0;      // s, from the mean wall time per finished case and the threads in use
};

struct ExecutionOptions {
  unsigned jobs = 1;  // threads (≥ 1)
  std::function<void(const ExecutionProgress&)> progress;  // after each case, under the store's lock
  std::string keep_directory;  // when set, every case's full results go there (run_case)
};

// Runs `cases` (indices of the campaign) on `options.jobs` threads, writing each to `store`.
// Returns the number of failed cases.
std::uint64_t run_cases(const Campaign& campaign, const std::vector<std::uint64_t>& cases, Store& store,
                        const ExecutionOptions& options);

// "[campaign] 12/30 cases, 1 failed, 1m02s elapsed, ETA 2m10s" (for a terminal line).
std::string progress_line(const ExecutionProgress& p);

}  // namespace sk::campaign
