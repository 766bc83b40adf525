// Writers of the machine-readable results of a closed-loop run (DESIGN.md §7): summary.json (one
// object per satellite, plus the fleet's closest pair), maneuvers.csv, timeline.csv, ephemeris.oem
// (CCSDS 502.0-B-2 OEM, KVN, one segment per satellite) and, for two or more satellites, pairs.csv;
// plus the human-readable summary table and a terminal progress bar.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

#include "sk/sim/results.hpp"

namespace sk::io {

class ResultsDirectory;

// The summary.json document (indented JSON text).
std::string summary_json(const sim::RunResults& results);
// The CSV files' text (for writers and tests).
std::string maneuvers_csv(const sim::RunResults& results);
std::string timeline_csv(const sim::RunResults& results);
std::string pairs_csv(const sim::RunResults& results);
// plans.csv (issue #13): satellite, plan epoch, key, value of every plan diagnostic; written when a
// planner returned any (the DA planner's per-cycle drift, ΔV, peak thrust, predicted miss).
std::string plans_csv(const sim::RunResults& results);
bool has_plan_diagnostics(const sim::RunResults& results);
// Issue #13 item 7: da_cycles.csv (one row per cycle of the DA planner: target error at the
// arc's end, time beyond each band edge in thrust and in drift, ΔV, propellant, peak thrust, plan
// CPU) and da_thrust.csv (the executed u(t), T(t) and the truth's m(t) over each arc); written when
// a planner reported thrust arcs.
std::string da_cycles_csv(const sim::RunResults& results);
std::string da_thrust_csv(const sim::RunResults& results);
bool has_arc_cycles(const sim::RunResults& results);
// conjunctions.csv (the [conjunctions] pipeline, issue #17): one row per assessment — satellite,
// planning epoch, object, TCA, miss (RTN), Mahalanobis distance, Pc and its method, whether it was
// above the threshold and what was done, the truth's closest approach, the CDM file written for
// it (cdm-NNNN-<object id>.kvn, CCSDS 508.0-B-1 by sk/io/cdm_screening). Written, with the CDMs,
// when the scenario has the section (header only when nothing came close).
std::string conjunctions_csv(const sim::RunResults& results);

// Writes the result files into `directory`, which appears whole or not at all (ResultsDirectory:
// the previous set stays until the new one is complete). Throws InputError for an unusable
// location, sk::Error on I/O failure.
void write_results(const sim::RunResults& results, const std::string& directory);
// The same into a prepared ResultsDirectory, which is committed.
void write_results(const sim::RunResults& results, ResultsDirectory& directory);

// A short table for the terminal: ΔV, firings, propellant, box statistics per satellite, the
// closest pair, wall time and warnings.
std::string summary_table(const sim::RunResults& results);

// A progress callback drawing "[#####-----]  42 %" on `out` (a terminal), redrawn in place.
std::function<void(double)> terminal_progress_bar(std::ostream& out);

}  // namespace sk::io
