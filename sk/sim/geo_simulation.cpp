#include "sk/sim/geo_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <random>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/env/gravity_harmonics.hpp"
#include "sk/env/gravity_model.hpp"
#include "sk/geo/conventional_planner.hpp"
#include "sk/geo/long_period_offsets.hpp"
#include "sk/geo/mean_elements.hpp"
#include "sk/orbit/synchronous.hpp"
#include "sk/propagate/propagator.hpp"
#include "sk/sim/slot_centre_forces.hpp"
#include "sk/sim/slot_frame.hpp"
#include "sk/sim/truth_model.hpp"
#include "sk/sim/truth_run.hpp"

namespace sk::sim {

namespace {

constexpr double day = 86400.0;
const double sidereal_day = constants::two_pi / era_rate;

// RK78 settings of the planner's prediction: 1 mm-level local error over the ~42,000 km orbit.
propagate::IntegratorSettings prediction_integrator() {
  propagate::IntegratorSettings p;
  p.kind = propagate::IntegratorKind::RK78;
  p.adaptive.abs_tol = 1e-4;
  p.adaptive.rel_tol = 1e-13;
  p.adaptive.initial_step = 300.0;
  p.adaptive.max_step = 3600.0;
  return p;
}

// Ballistic prediction from one orbit-determination state, with checkpoints every hour so that the
// planner's daily means need only short propagations.
class BallisticPredictor final : public geo::Predictor {
 public:
  BallisticPredictor(const Dynamics& dynamics, const SlotFrame& frame,
                     const geo::LongPeriodOffsets& offsets, const Epoch& start, const Vec6d& state,
                     const Epoch& horizon, long& evaluations)
      : dynamics_(dynamics), frame_(frame), offsets_(offsets), evaluations_(evaluations) {
    propagate::PropagationRequest req;
    req.start = start;
    req.initial_state = state;
    req.end = horizon;
    req.output_step = checkpoint_step;
    const auto result = propagate::propagate(dynamics_, prediction_integrator(), req);
    evaluations_ += result.evaluations;
    for (const auto& s : result.samples) checkpoints_.push_back(s);
  }

  orbit::SynchronousElements mean_elements(const Epoch& epoch) const override {
    const orbit::SynchronousElements daily =
        geo::daily_mean_elements([this](const Epoch& t) { return osculating(t); }, epoch, 24);
    return orbit::synchronous_from_vector(orbit::to_vector(daily) -
                                          orbit::to_vector(offsets_.offset(epoch)));
  }

  orbit::SynchronousElements osculating(const Epoch& t) const {
    return frame_.elements(t, state_at(t));
  }

 private:
  Vec6d state_at(const Epoch& t) const {
    if (t < checkpoints_.front().epoch || t > checkpoints_.back().epoch)
      throw Error("prediction requested outside its span at " + t.to_iso());
    // last checkpoint at or before t
    auto it = std::upper_bound(checkpoints_.begin(), checkpoints_.end(), t,
                               [](const Epoch& e, const propagate::SampledState& s) { return e < s.epoch; });
    --it;
    if (t - it->epoch < 1e-6) return it->state;
    propagate::PropagationRequest req;
    req.start = it->epoch;
    req.initial_state = it->state;
    req.end = t;
    const auto result = propagate::propagate(dynamics_, prediction_integrator(), req);
    evaluations_ += result.evaluations;
    return result.final_state.state;
  }

  static constexpr double checkpoint_step = 3600.0;
  const Dynamics& dynamics_;
  const SlotFrame& frame_;
  const geo::LongPeriodOffsets& offsets_;
  long& evaluations_;
  std::vector<propagate::SampledState> checkpoints_;
};

void check_scenario(const GeoScenario& s) {
  geo::check_slot(s.slot);
  if (!(s.duration > 0.0)) throw InputError(s.source, 0, "time.duration_days", "must be positive");
  if (s.schedule.days.empty()) throw InputError(s.source, 0, "strategy.schedule", "is empty");
  // The conventional planner plans on OD days; the convex planner plans at every cycle start (or
  // replanning epoch) from the OD of that instant, its OD days are days without firing.
  if (s.planner == "conventional" && s.schedule.days.front() != maneuver::DayActivity::orbit_determination)
    throw InputError(s.source, 0, "strategy.schedule",
                     "the first day of the cycle must be an orbit-determination day (\"OD\")");
  if (s.planner != "conventional" && s.planner != "convex")
    throw InputError(s.source, 0, "strategy.planner", "unknown planner '" + s.planner + "'");
  if (s.planner == "conventional" || s.convex.mode == ConvexMode::split)
    for (const char* name : {"N", "E", "W"}) s.thrusters.index_of(name);
}

}  // namespace

SimulationResults run_simulation(const GeoScenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_scenario(scenario);
  if (scenario.planner == "convex") return detail::run_convex_simulation(scenario, options);

  SimulationResults out = detail::new_results(scenario, options);

  // The farthest target of a plan after its burn day; predictions reach past the run's end by this
  // plus one schedule cycle at most.
  const double target_delay =
      std::max(scenario.conventional.ew_cycle_duration, scenario.conventional.ns_target_delay);
  const double look_ahead =
      target_delay + static_cast<double>(scenario.schedule.cycle_days()) * day + day;
  auto rotation = std::make_shared<const EarthRotation>(scenario.epoch - day,
                                                        out.end + look_ahead, EarthOrientationSource{});
  const SlotFrame frame(rotation, scenario.slot.longitude);
  const Dynamics dynamics = detail::make_dynamics(scenario, rotation);
  // SRP modelling error (seed-002 §2.8): the truth's C_R scaled by one factor per run.
  const Dynamics truth_dynamics =
      detail::make_dynamics(scenario, rotation, detail::srp_scale_factor(scenario.errors, out.seed));

  geo::PlanningGeometry geometry;
  geometry.slot_right_ascension = [&frame](const Epoch& t) { return frame.slot_right_ascension(t); };
  geometry.sun_right_ascension = [&frame, &dynamics](const Epoch& t) {
    return frame.right_ascension(t, dynamics.ephemeris->sun(t));
  };
  geo::ConventionalPlannerSettings planner = scenario.conventional;
  planner.longitude_acceleration_sign =
      geo::j22_longitude_acceleration(scenario.slot.longitude) >= 0.0 ? 1.0 : -1.0;

  detail::OrbitDetermination od(scenario.orbit_determination, out.seed);
  // Mean initial elements: x^o2m of the epoch from the slot-centre tables of the year (the
  // luni-solar fits depend on the span), built only for this.
  std::optional<geo::SlotCentreTables> tables;
  if (scenario.initial_elements_mean)
    tables.emplace(slot_centre_forces(dynamics, frame), scenario.epoch - day, out.end + day);
  detail::TruthRun truth(scenario, options, frame, truth_dynamics, out,
                         detail::initial_state(scenario, frame, tables ? &*tables : nullptr,
                                               geometry.sun_right_ascension(scenario.epoch)));

  // AT1 of seed-002 Table 4.1: the luni-solar offsets at the slot centre, once per run.
  geo::LongPeriodOffsets offsets;
  if (scenario.mean_elements == MeanElementModel::luni_solar_filtered) {
    const geo::SlotCentreForces slot_forces = slot_centre_forces(dynamics, frame);
    offsets = geo::LongPeriodOffsets(slot_forces.third_body_rtn, geometry.slot_right_ascension,
                                     scenario.epoch - day, out.end + look_ahead - day);
  }

  const long total_days = static_cast<long>(std::ceil(scenario.duration / day - 1e-9));

  // Day indices of orbit-determination days: plans are made there and cover the burn days up to
  // the next orbit-determination day; the truth is propagated from one OD day to the next.
  std::vector<long> od_days =
      scenario.schedule.run_days_with(maneuver::DayActivity::orbit_determination, total_days);
  od_days.push_back(total_days);

  for (std::size_t k = 0; k + 1 < od_days.size(); ++k) {
    const long od_day = od_days[k];
    const Epoch od_epoch = scenario.epoch + static_cast<double>(od_day) * day;
    const Epoch segment_end = std::min(scenario.epoch + static_cast<double>(od_days[k + 1]) * day, out.end);

    // --- plan ---------------------------------------------------------------------------------
    std::vector<maneuver::ImpulsiveBurn> impulses;
    const Vec6d estimate = od.estimate(truth.state());
    std::vector<long> burn_days;
    for (long d = od_day + 1; d < od_days[k + 1]; ++d) {
      const auto activity = scenario.schedule.activity(d);
      if (activity == maneuver::DayActivity::north_south || activity == maneuver::DayActivity::east_west)
        burn_days.push_back(d);
    }
    if (!burn_days.empty()) {
      // Predict to the last target plus half a day for its daily mean (and a little margin).
      const Epoch horizon = scenario.epoch + static_cast<double>(burn_days.back()) * day +
                            target_delay + 0.5 * sidereal_day + 600.0;
      const BallisticPredictor predictor(dynamics, frame, offsets, od_epoch, estimate, horizon,
                                         out.prediction_evaluations);
      for (long d : burn_days) {
        const Epoch window = scenario.epoch + static_cast<double>(d) * day;
        if (scenario.schedule.activity(d) == maneuver::DayActivity::north_south) {
          impulses.push_back(
              geo::plan_north_south(predictor, geometry, scenario.thrusters, planner, window));
        } else {
          for (const auto& b :
               geo::plan_east_west(predictor, geometry, scenario.thrusters, planner, window))
            impulses.push_back(b);
        }
      }
    }
    const maneuver::ManeuverPlan plan = maneuver::finite_plan_from_impulses(
        impulses, scenario.thrusters, truth.mass(), scenario.spacecraft.mass_depletion);
    out.metrics.firings_dropped += static_cast<int>(plan.dropped.size());

    // --- execute ------------------------------------------------------------------------------
    truth.execute(plan.burns, segment_end);
  }
  detail::add_summary_warnings(scenario, out);
  out.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace sk::sim
