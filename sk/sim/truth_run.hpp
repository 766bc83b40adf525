// The truth run of a closed-loop GEO simulation: executes burns (with the execution errors of
// seed-002 §2.8 when configured) through the propagator and records the timeline, ephemeris and box
// metrics of the results contract (DESIGN.md §7). Internal to sk/sim.
#pragma once

#include <random>
#include <vector>

#include "sk/dynamics/dynamics.hpp"
#include "sk/maneuver/burn.hpp"
#include "sk/propagate/propagator.hpp"
#include "sk/sim/geo_scenario.hpp"
#include "sk/sim/geo_simulation.hpp"
#include "sk/sim/slot_frame.hpp"
#include "sk/sim/truth_model.hpp"

namespace sk::sim::detail {

// The truth trajectory of one run: executes burns, samples the box metrics, timeline and ephemeris.
class TruthRun {
 public:
  // Starts from `initial_state` (GCRF) at the scenario's epoch.
  TruthRun(const GeoScenario& scenario, const RunOptions& options, const SlotFrame& frame,
           const Dynamics& dynamics, SimulationResults& out, const Vec6d& initial_state);

  const Epoch& now() const { return now_; }
  const Vec6d& state() const { return state_; }
  double mass() const { return mass_; }

  // Propagates from now() to `until` executing `burns`, which must lie inside [now(), until];
  // burns that would end after the run's end are dropped with a warning. With execution errors
  // each burn is first perturbed (seed-002 eqs. 2.54–2.59); the realised Δv enters the metrics.
  void execute(std::vector<maneuver::Burn> burns, const Epoch& until);

 private:
  bool record(const propagate::SampledState& s);

  const GeoScenario& scenario_;
  const RunOptions& options_;
  const SlotFrame& frame_;
  const Dynamics& dynamics_;
  SimulationResults& out_;
  propagate::IntegratorSettings integrator_;
  std::mt19937_64 execution_rng_;
  Vec6d state_;
  double mass_;
  Epoch now_;
  double next_timeline_ = 0.0, next_ephemeris_ = 0.0;
  bool first_sample_ = true;
};

}  // namespace sk::sim::detail

namespace sk::sim::detail {
// The results of a run before it starts: scenario name and source, span, seed (the option's seed
// overrides the scenario's).
SimulationResults new_results(const GeoScenario& scenario, const RunOptions& options);

// Warnings every run ends with: propellant beyond the tank, burns dropped for the minimum on-time.
void add_summary_warnings(const GeoScenario& scenario, SimulationResults& out);

// The closed loop with the convex planner (seed-002 §4.3–4.4), in sk/sim/convex_simulation.cpp.
SimulationResults run_convex_simulation(const GeoScenario& scenario, const RunOptions& options);
}  // namespace sk::sim::detail
