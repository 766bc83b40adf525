#include "sk/sim/ballistic.hpp"

#include <cmath>
#include <memory>
#include <optional>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/geo/slot_frame.hpp"
#include "sk/geo/slot_planning.hpp"
#include "sk/sim/initial_state.hpp"

namespace sk::sim {

std::vector<BallisticTrajectory> propagate_ballistic(const Scenario& scenario, const ForceModelEnvironment& env,
                                                     const propagate::Sgp4* initial_elements) {
  if (initial_elements && scenario.satellites.size() != 1)
    throw InternalError("propagate_ballistic: element sets replace the initial state of one satellite");
  std::vector<BallisticTrajectory> all;
  for (const auto& sat : scenario.satellites) {
    std::optional<geo::SlotPlanningEnvironment> slot;
    if (sat.slot) {
      slot.emplace();
      slot->slot = scenario.slots[*sat.slot].slot;
      slot->frame = std::make_shared<const geo::SlotFrame>(env.rotation, slot->slot.longitude);
    }
    if (!initial_elements && sat.initial_state.kind == InitialState::Kind::synchronous && sat.initial_state.mean)
      throw InputError(scenario.source, 0, "initial_state.elements",
                       "mean initial elements need the planners' slot-centre tables: run the scenario with its "
                       "planner (`stationkeep run`, stationkeep.run())");
    propagate::PropagationRequest req;
    req.start = scenario.epoch;
    req.end = scenario.end();
    req.output_step = scenario.output.ephemeris_step;
    req.initial_state = initial_elements ? initial_elements->state_gcrf(scenario.epoch, eop_at(env, scenario.epoch))
                                         : initial_state_gcrf(sat, scenario.epoch, env, slot ? &*slot : nullptr);
    req.initial_mass = sat.spacecraft.mass;
    all.push_back({sat.name, sat.object_id,
                   propagate::propagate(make_dynamics(env, sat.spacecraft), scenario.truth_integrator, req)});
  }
  return all;
}

EarthFixedPosition earth_fixed_position(const ForceModelEnvironment& env, const Epoch& epoch, const Vec3d& position_gcrf) {
  const FrameRotation rot = frame_rotation(Frame::GCRF, Frame::ITRF, epoch, eop_at(env, epoch));
  const Vec3d r = rot.rotation * position_gcrf;
  return {std::atan2(r.y(), r.x()) / constants::deg, std::asin(r.z() / r.norm()) / constants::deg, r.norm()};
}

}  // namespace sk::sim
