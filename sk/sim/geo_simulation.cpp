#include "sk/sim/geo_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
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

namespace sk::sim {

namespace {

constexpr double day = 86400.0;
const double sidereal_day = constants::two_pi / era_rate;

Dynamics make_dynamics(const GeoScenario& s, std::shared_ptr<const EarthRotation> rotation) {
  Dynamics d;
  d.reference_epoch = rotation->reference();
  d.earth_rotation = std::move(rotation);
  const GravityModel model = default_gravity_model();
  if (s.force_model.gravity_degree > model.max_degree)
    throw InputError(s.source, 0, "force_model.gravity_degree",
                     "the embedded gravity field (" + model.name + ") stops at degree " +
                         std::to_string(model.max_degree));
  d.gravity_field = std::make_shared<SphericalHarmonicGravity>(model, s.force_model.gravity_degree,
                                                               s.force_model.gravity_order);
  d.central_gm = model.gm;
  d.ephemeris = make_low_precision_ephemeris();  // the analytic models of seed-002 Table 2.4
  d.sun_gravity = s.force_model.sun;
  d.moon_gravity = s.force_model.moon;
  d.solar_radiation_pressure = s.force_model.srp;
  d.shadow = s.force_model.eclipses ? ShadowModel::Conical : ShadowModel::None;
  d.spacecraft.mass = s.spacecraft.mass;
  d.spacecraft.srp_area = s.spacecraft.srp_area;
  d.spacecraft.cr = s.spacecraft.reflectivity;
  return d;
}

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

// Orbit determination: the true state, plus (covariance model) an RTN error drawn from N(0, C).
class OrbitDetermination {
 public:
  OrbitDetermination(const OrbitDeterminationSettings& settings, std::uint64_t seed)
      : settings_(settings), generator_(seed) {
    if (settings.model == OrbitDeterminationModel::covariance) {
      Eigen::LLT<Mat6d> llt(settings.covariance_rtn);
      if (llt.info() != Eigen::Success)
        throw InputError("orbit-determination covariance is not positive definite");
      cholesky_ = llt.matrixL();
    }
  }
  Vec6d estimate(const Vec6d& truth) {
    if (settings_.model == OrbitDeterminationModel::perfect) return truth;
    Vec6d z;
    for (int k = 0; k < 6; ++k) z(k) = normal_(generator_);
    const Vec6d error_rtn = cholesky_ * z;
    const Vec3d r = truth.head<3>(), v = truth.tail<3>();
    Mat3d rtn;
    rtn.col(0) = r.normalized();
    rtn.col(2) = r.cross(v).normalized();
    rtn.col(1) = rtn.col(2).cross(rtn.col(0));
    Vec6d out = truth;
    out.head<3>() += rtn * error_rtn.head<3>();
    out.tail<3>() += rtn * error_rtn.tail<3>();
    return out;
  }

 private:
  OrbitDeterminationSettings settings_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Mat6d cholesky_ = Mat6d::Zero();
};

void check_scenario(const GeoScenario& s) {
  geo::check_slot(s.slot);
  if (!(s.duration > 0.0)) throw InputError(s.source, 0, "time.duration_days", "must be positive");
  if (s.schedule.days.empty()) throw InputError(s.source, 0, "strategy.schedule", "is empty");
  if (s.schedule.days.front() != maneuver::DayActivity::orbit_determination)
    throw InputError(s.source, 0, "strategy.schedule",
                     "the first day of the cycle must be an orbit-determination day (\"OD\")");
  if (s.planner != "conventional")
    throw InputError(s.source, 0, "strategy.planner", "unknown planner '" + s.planner + "'");
  for (const char* name : {"N", "E", "W"}) s.thrusters.index_of(name);
}

}  // namespace

SimulationResults run_simulation(const GeoScenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_scenario(scenario);

  SimulationResults out;
  out.scenario_name = scenario.name;
  out.scenario_source = scenario.source;
  out.start = scenario.epoch;
  out.end = scenario.epoch + scenario.duration;
  out.seed = options.seed.value_or(scenario.seed);

  // The farthest target of a plan after its burn day; predictions reach past the run's end by this
  // plus one schedule cycle at most.
  const double target_delay =
      std::max(scenario.conventional.ew_cycle_duration, scenario.conventional.ns_target_delay);
  const double look_ahead =
      target_delay + static_cast<double>(scenario.schedule.cycle_days()) * day + day;
  auto rotation = std::make_shared<const EarthRotation>(scenario.epoch - day,
                                                        out.end + look_ahead, EarthOrientationSource{});
  const SlotFrame frame(rotation, scenario.slot.longitude);
  const Dynamics dynamics = make_dynamics(scenario, rotation);

  propagate::IntegratorSettings truth_integrator;
  truth_integrator.kind = propagate::IntegratorKind::RK4;
  truth_integrator.rk4_step = scenario.force_model.step;

  geo::PlanningGeometry geometry;
  geometry.slot_right_ascension = [&frame](const Epoch& t) { return frame.slot_right_ascension(t); };
  geometry.sun_right_ascension = [&frame, &dynamics](const Epoch& t) {
    return frame.right_ascension(t, dynamics.ephemeris->sun(t));
  };
  geo::ConventionalPlannerSettings planner = scenario.conventional;
  planner.longitude_acceleration_sign =
      geo::j22_longitude_acceleration(scenario.slot.longitude) >= 0.0 ? 1.0 : -1.0;

  OrbitDetermination od(scenario.orbit_determination, out.seed);

  // AT1 of seed-002 Table 4.1: the luni-solar offsets at the slot centre, once per run.
  geo::LongPeriodOffsets offsets;
  if (scenario.mean_elements == MeanElementModel::luni_solar_filtered) {
    const geo::SlotCentreForces slot_forces = slot_centre_forces(dynamics, frame);
    offsets = geo::LongPeriodOffsets(slot_forces.third_body_rtn, geometry.slot_right_ascension,
                                     scenario.epoch - day, out.end + look_ahead - day);
  }

  Vec6d state;
  if (scenario.initial_frame == InitialElementFrame::cirs) {
    state = frame.state_from_elements(scenario.epoch, scenario.initial_elements);
  } else {
    // EME2000 axes ≈ GCRF (the 17 mas frame bias is far below these elements' precision).
    const auto c = orbit::synchronous_to_cartesian(scenario.initial_elements, scenario.slot.longitude,
                                                   orbit::gmst82_ut1_equals_utc(scenario.epoch),
                                                   constants::gm_earth, constants::earth_sidereal_rate);
    state << c.r, c.v;
  }
  double mass = scenario.spacecraft.mass;
  Epoch now = scenario.epoch;
  const long total_days = static_cast<long>(std::ceil(scenario.duration / day - 1e-9));

  // Day indices of orbit-determination days: plans are made there and cover the burn days up to
  // the next orbit-determination day; the truth is propagated from one OD day to the next.
  std::vector<long> od_days;
  for (long d = 0; d < total_days; ++d)
    if (scenario.schedule.activity(d) == maneuver::DayActivity::orbit_determination) od_days.push_back(d);
  od_days.push_back(total_days);

  const double box_lon = scenario.slot.longitude_half_width;
  const double box_lat = scenario.slot.latitude_half_width;
  double next_timeline = 0.0, next_ephemeris = 0.0;

  auto record = [&](const propagate::SampledState& s) {
    const double since = s.epoch - scenario.epoch;
    const auto ll = frame.longitude_latitude(s.epoch, s.state.head<3>());
    auto& m = out.metrics;
    m.max_abs_longitude_offset = std::max(m.max_abs_longitude_offset, std::abs(ll.longitude_offset));
    m.max_abs_latitude = std::max(m.max_abs_latitude, std::abs(ll.latitude));
    if (since + 1e-6 >= next_timeline) {
      out.timeline.push_back({s.epoch, ll.longitude_offset, ll.latitude,
                              frame.elements(s.epoch, s.state), s.mass});
      next_timeline += scenario.output.timeline_step;
    }
    if (since + 1e-6 >= next_ephemeris) {
      out.ephemeris.push_back({s.epoch, s.state});
      next_ephemeris += scenario.output.ephemeris_step;
    }
    return std::abs(ll.longitude_offset) > box_lon || std::abs(ll.latitude) > box_lat;
  };

  bool first_sample = true;
  for (std::size_t k = 0; k + 1 < od_days.size(); ++k) {
    const long od_day = od_days[k];
    const Epoch od_epoch = scenario.epoch + static_cast<double>(od_day) * day;
    const Epoch segment_end = std::min(scenario.epoch + static_cast<double>(od_days[k + 1]) * day, out.end);

    // --- plan ---------------------------------------------------------------------------------
    std::vector<maneuver::ImpulsiveBurn> impulses;
    const Vec6d estimate = od.estimate(state);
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
        impulses, scenario.thrusters, mass, scenario.spacecraft.mass_depletion);
    out.metrics.firings_dropped += static_cast<int>(plan.dropped.size());

    // --- execute ------------------------------------------------------------------------------
    propagate::PropagationRequest req;
    req.start = now;
    req.initial_state = state;
    req.initial_mass = mass;
    req.end = segment_end;
    req.output_step = options.metric_step;
    req.integrate_mass = scenario.spacecraft.mass_depletion;
    std::vector<maneuver::Burn> burns;
    for (const auto& b : plan.burns) {
      if (segment_end == out.end && b.end() > out.end) {
        out.warnings.push_back("burn planned for " + b.start.to_iso() +
                               " ends after the run and was not executed");
        continue;
      }
      burns.push_back(b);
    }
    for (const auto& b : burns) {
      if (b.end() > segment_end || b.start < now) {
        throw Error("burn at " + b.start.to_iso() + " falls outside its planning segment; the "
                    "schedule needs an orbit-determination day after each burn day");
      }
      FiniteBurn fb;
      fb.start = b.start;
      fb.duration = b.duration;
      fb.thrust = b.thrust;
      fb.isp = scenario.thrusters.thrusters[static_cast<std::size_t>(b.thruster)].isp;
      fb.direction = b.direction_rtn;
      fb.axes = ThrustAxes::RTN;
      req.burns.push_back(fb);
    }
    const auto result = propagate::propagate(dynamics, truth_integrator, req);
    out.truth_evaluations += result.evaluations;
    for (std::size_t i = first_sample ? 0 : 1; i < result.samples.size(); ++i) {
      const bool outside = record(result.samples[i]);
      if (outside && i > 0)
        out.metrics.time_outside_box += result.samples[i].epoch - result.samples[i - 1].epoch;
    }
    first_sample = false;

    for (const auto& b : burns) {
      const auto& thruster = scenario.thrusters.thrusters[static_cast<std::size_t>(b.thruster)];
      // Without execution errors the finite burn delivers its planned Δv (its duration was sized
      // for the mass at that burn).
      const double dv = b.delta_v;
      auto& m = out.metrics;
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
      out.burns.push_back(b);
    }
    state = result.final_state.state;
    if (scenario.spacecraft.mass_depletion) mass = result.final_state.mass;
    now = segment_end;
    check_finite_all(state, "truth state");
    if (options.progress) options.progress((now - scenario.epoch) / scenario.duration);
  }
  if (scenario.spacecraft.propellant_mass > 0.0 &&
      out.metrics.propellant_mass > scenario.spacecraft.propellant_mass)
    out.warnings.push_back("propellant used (" + std::to_string(out.metrics.propellant_mass) +
                           " kg) exceeds the propellant on board (" +
                           std::to_string(scenario.spacecraft.propellant_mass) + " kg)");
  if (out.metrics.firings_dropped > 0)
    out.warnings.push_back(std::to_string(out.metrics.firings_dropped) +
                           " impulses were below the minimum on-time and were not executed");

  out.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace sk::sim
