// The propagator facade: one call takes a force-model composition (Dynamics), an integrator choice
// with its tolerances, finite burns and event detectors, and returns a sampled ephemeris, the located
// events and the final state. Integration is split at burn edges (known discontinuities of the
// thrust, so no step straddles one); events are located on the dense output of each step. A second
// entry point integrates the variational equations for the state transition matrix and parameter
// sensitivities.
#pragma once

#include <span>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/propagate/equations_of_motion.hpp"
#include "sk/propagate/events.hpp"
#include "sk/propagate/runge_kutta.hpp"

namespace sk::propagate {

enum class IntegratorKind { RK78, RK4 };

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::RK78;
  AdaptiveSettings adaptive;   // RK78
  double rk4_step = 30.0;      // s
  // Switching functions are checked at step ends and, when > 0, at least this often (s) through the
  // dense output, so that two sign changes within one step are not missed.
  double event_check_interval = 0.0;
  double event_time_tolerance = 1e-4;  // s
};

struct SampledState {
  Epoch epoch;
  Vec6d state = Vec6d::Zero();  // GCRF, m and m/s
  double mass = 0.0;            // kg
};

struct PropagationRequest {
  Epoch start;
  Vec6d initial_state = Vec6d::Zero();  // GCRF at start
  double initial_mass = 0.0;            // kg; 0 = dynamics.spacecraft.mass
  Epoch end;
  double output_step = 0.0;  // s; 0 = only the start and end states
  std::vector<FiniteBurn> burns;
  bool integrate_mass = true;  // mass as 7th state while burns are present
  std::vector<EventDetector> events;
};

struct PropagationResult {
  std::vector<SampledState> samples;  // start, every output_step, end (or the terminal event)
  std::vector<Event> events;          // in time order; burn edges appear as burn_start/burn_stop
  SampledState final_state;
  bool stopped_by_event = false;
  long evaluations = 0;
  long steps = 0;
};

// Throws InputError for an inconsistent request (non-finite state, zero-length burn, ...).
PropagationResult propagate(const Dynamics& dynamics, const IntegratorSettings& integrator,
                            const PropagationRequest& request);

struct StmResult {
  Epoch epoch;
  Vec6d state = Vec6d::Zero();
  Mat6d stm = Mat6d::Identity();      // ∂y(t)/∂y(t0)
  Eigen::MatrixXd parameter_columns;  // 6 × n_parameters: ∂y(t)/∂p
};

// Orbit + variational equations from start to end (mass held constant). Step-size control uses the
// orbit components only.
StmResult propagate_with_stm(const Dynamics& dynamics, const IntegratorSettings& integrator,
                             const Epoch& start, const Vec6d& initial_state, const Epoch& end,
                             std::span<const SensitivityParameter> parameters = {},
                             const std::vector<FiniteBurn>& burns = {});

}  // namespace sk::propagate
