#include "sk/sim/truth_run.hpp"

#include <algorithm>
#include <cmath>

#include "sk/core/error.hpp"
#include "sk/maneuver/execution_errors.hpp"

namespace sk::sim::detail {

TruthRun::TruthRun(const GeoScenario& scenario, const RunOptions& options, const SlotFrame& frame,
                   const Dynamics& dynamics, SimulationResults& out, const Vec6d& initial_state)
    : scenario_(scenario),
      options_(options),
      frame_(frame),
      dynamics_(dynamics),
      out_(out),
      // A stream of its own (seed + 1) so that execution errors do not shift the OD draws.
      execution_rng_(out.seed + 1),
      state_(initial_state),
      mass_(scenario.spacecraft.mass),
      now_(scenario.epoch) {
  integrator_.kind = propagate::IntegratorKind::RK4;
  integrator_.rk4_step = scenario.force_model.step;
}

bool TruthRun::record(const propagate::SampledState& s) {
  const double since = s.epoch - scenario_.epoch;
  const auto ll = frame_.longitude_latitude(s.epoch, s.state.head<3>());
  auto& m = out_.metrics;
  m.max_abs_longitude_offset = std::max(m.max_abs_longitude_offset, std::abs(ll.longitude_offset));
  m.max_abs_latitude = std::max(m.max_abs_latitude, std::abs(ll.latitude));
  if (since + 1e-6 >= next_timeline_) {
    out_.timeline.push_back({s.epoch, ll.longitude_offset, ll.latitude, frame_.elements(s.epoch, s.state), s.mass});
    next_timeline_ += scenario_.output.timeline_step;
  }
  if (since + 1e-6 >= next_ephemeris_) {
    out_.ephemeris.push_back({s.epoch, s.state});
    next_ephemeris_ += scenario_.output.ephemeris_step;
  }
  return std::abs(ll.longitude_offset) > scenario_.slot.longitude_half_width ||
         std::abs(ll.latitude) > scenario_.slot.latitude_half_width;
}

void TruthRun::execute(std::vector<maneuver::Burn> burns, const Epoch& until) {
  const ErrorSettings& errors = scenario_.errors;
  const bool execution_errors = errors.thrust_magnitude_sigma > 0.0 || errors.thrust_direction_sigma > 0.0;
  maneuver::ExecutionErrorModel model;
  model.thrust_magnitude_sigma = errors.thrust_magnitude_sigma;
  model.thrust_direction_sigma = errors.thrust_direction_sigma;

  propagate::PropagationRequest req;
  req.start = now_;
  req.initial_state = state_;
  req.initial_mass = mass_;
  req.end = until;
  req.output_step = options_.metric_step;
  req.integrate_mass = scenario_.spacecraft.mass_depletion;
  std::vector<maneuver::Burn> executed;
  for (auto& b : burns) {
    if (until == out_.end && b.end() > out_.end) {
      out_.warnings.push_back("burn planned for " + b.start.to_iso() + " ends after the run and was not executed");
      continue;
    }
    if (b.end() > until + 1e-6 || b.start < now_ - 1e-6)
      throw Error("burn at " + b.start.to_iso() + " falls outside its execution segment");
    if (execution_errors) b = maneuver::perturbed_burn(b, model, execution_rng_);
    FiniteBurn fb;
    fb.start = b.start;
    fb.duration = b.duration;
    fb.thrust = b.thrust;
    fb.isp = scenario_.thrusters.thrusters[static_cast<std::size_t>(b.thruster)].isp;
    fb.direction = b.direction_rtn;
    fb.axes = ThrustAxes::RTN;
    req.burns.push_back(fb);
    executed.push_back(b);
  }
  const auto result = propagate::propagate(dynamics_, integrator_, req);
  out_.truth_evaluations += result.evaluations;
  for (std::size_t i = first_sample_ ? 0 : 1; i < result.samples.size(); ++i) {
    const bool outside = record(result.samples[i]);
    if (outside && i > 0) out_.metrics.time_outside_box += result.samples[i].epoch - result.samples[i - 1].epoch;
  }
  first_sample_ = false;

  for (const auto& b : executed) {
    const auto& thruster = scenario_.thrusters.thrusters[static_cast<std::size_t>(b.thruster)];
    const double dv = b.delta_v;
    auto& m = out_.metrics;
    m.dv_total += dv;
    m.firings_total += 1;
    if (b.purpose == "NS") {
      m.dv_ns += dv;
      m.firings_ns += 1;
    } else {
      m.dv_ew += dv;
      m.firings_ew += 1;
    }
    m.propellant_mass += maneuver::propellant_mass(b.duration, b.thrust, thruster.isp);
    out_.burns.push_back(b);
  }
  state_ = result.final_state.state;
  if (scenario_.spacecraft.mass_depletion) mass_ = result.final_state.mass;
  now_ = until;
  check_finite_all(state_, "truth state");
  if (options_.progress) options_.progress((now_ - scenario_.epoch) / scenario_.duration);
}

SimulationResults new_results(const GeoScenario& scenario, const RunOptions& options) {
  SimulationResults out;
  out.scenario_name = scenario.name;
  out.scenario_source = scenario.source;
  out.start = scenario.epoch;
  out.end = scenario.epoch + scenario.duration;
  out.seed = options.seed.value_or(scenario.seed);
  return out;
}

void add_summary_warnings(const GeoScenario& scenario, SimulationResults& out) {
  if (scenario.spacecraft.propellant_mass > 0.0 && out.metrics.propellant_mass > scenario.spacecraft.propellant_mass)
    out.warnings.push_back("propellant used (" + std::to_string(out.metrics.propellant_mass) +
                           " kg) exceeds the propellant on board (" +
                           std::to_string(scenario.spacecraft.propellant_mass) + " kg)");
  if (out.metrics.firings_dropped > 0)
    out.warnings.push_back(std::to_string(out.metrics.firings_dropped) +
                           " burns were below the minimum on-time and were not executed");
}

}  // namespace sk::sim::detail
