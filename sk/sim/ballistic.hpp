// A scenario's satellites flown without their planners: each from its initial state (or from the
// SGP4 state of one element set at the scenario epoch, Vallado et al. 2006, TEME → GCRF with the
// scenario's EOP) with the scenario's truth force model and integrator over the scenario's span,
// sampled at its ephemeris step. What `stationkeep propagate` and stationkeep.propagate() (Python)
// write; the Earth-fixed longitude, latitude and radius of each sample (ITRF with the scenario's
// EOP) beside it.
#pragma once

#include <string>
#include <vector>

#include "sk/propagate/propagator.hpp"
#include "sk/propagate/sgp4.hpp"
#include "sk/sim/force_model.hpp"
#include "sk/sim/scenario.hpp"

namespace sk::sim {

struct BallisticTrajectory {
  std::string name, object_id;
  propagate::PropagationResult result;
};

// Every satellite of `scenario` in order. `initial_elements` (may be null; the scenario must then
// have one satellite) replaces the initial state. Throws InputError when a satellite's initial state
// is mean synchronous elements (they need the planners' slot-centre tables: the scenario must be
// run with its planner) and the propagator's errors.
std::vector<BallisticTrajectory> propagate_ballistic(const Scenario& scenario, const ForceModelEnvironment& environment,
                                                     const propagate::Sgp4* initial_elements);

// Earth-fixed position of a GCRF position at an epoch: geocentric longitude and latitude (deg) and
// radius (m) in ITRF with the environment's EOP.
struct EarthFixedPosition {
  double longitude_deg = 0.0, latitude_deg = 0.0, radius_m = 0.0;
};
EarthFixedPosition earth_fixed_position(const ForceModelEnvironment& environment, const Epoch& epoch,
                                        const Vec3d& position_gcrf);

}  // namespace sk::sim
