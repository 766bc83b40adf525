// Closed-loop GEO station-keeping simulation (seed-002 Fig. 2.19): truth propagation (gravity field,
// Sun, Moon, SRP with eclipses, through the propagator facade), orbit determination (perfect, or the
// truth plus a seeded draw from an RTN covariance, seed-002 Table 2.5), the conventional planner on
// the weekly schedule, execution of the plan as finite burns, and the metrics and timeline of the
// results contract (DESIGN.md §7).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/maneuver/burn.hpp"
#include "sk/orbit/states.hpp"
#include "sk/sim/geo_scenario.hpp"

namespace sk::sim {

struct TimelineSample {
  Epoch epoch;
  double longitude_offset = 0.0;  // rad, east longitude − slot longitude
  double latitude = 0.0;          // rad, geocentric
  orbit::SynchronousElements elements;  // osculating
  double mass = 0.0;              // kg
};

struct EphemerisSample {
  Epoch epoch;
  Vec6d state_gcrf = Vec6d::Zero();  // m, m/s
};

struct StationKeepingMetrics {
  double dv_total = 0.0, dv_ns = 0.0, dv_ew = 0.0;  // m/s, realised (thrust · duration / mass)
  int firings_total = 0, firings_ns = 0, firings_ew = 0;
  int firings_dropped = 0;  // impulses below the minimum on-time
  double propellant_mass = 0.0;        // kg
  double max_abs_longitude_offset = 0.0;  // rad
  double max_abs_latitude = 0.0;          // rad
  double time_outside_box = 0.0;          // s (sampled at the metric step)
};

struct SimulationResults {
  std::string scenario_name;
  std::string scenario_source;
  Epoch start, end;
  std::uint64_t seed = 0;
  std::vector<maneuver::Burn> burns;
  std::vector<TimelineSample> timeline;
  std::vector<EphemerisSample> ephemeris;
  StationKeepingMetrics metrics;
  std::vector<std::string> warnings;
  double wall_time = 0.0;  // s
  long truth_evaluations = 0;
  long prediction_evaluations = 0;
};

struct RunOptions {
  std::optional<std::uint64_t> seed;              // overrides the scenario's seed
  std::function<void(double fraction)> progress;  // called now and then with 0 … 1
  double metric_step = 600.0;  // s between the truth samples the box metrics are taken from
};

// Throws InputError for a scenario the simulator cannot run, NumericalError if a state goes bad.
SimulationResults run_simulation(const GeoScenario& scenario, const RunOptions& options = {});

}  // namespace sk::sim
