// Closed-loop station keeping with the convex planner (seed-002 Fig. 2.19, §4.3–4.4): at every
// planning epoch the orbit determination gives the osculating synchronous elements, the planner
// solves the LP over its horizon with the slot-centre tables (u_d and x^o2m, tasks AT1–AT6), the
// solution is post-processed into on/off burns (§4.3.3) and the truth executes them (with the
// execution errors of §2.8 when configured) up to the next planning epoch.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/geo/conventional_planner.hpp"
#include "sk/geo/convex_planner.hpp"
#include "sk/geo/slot.hpp"
#include "sk/geo/slot_centre_tables.hpp"
#include "sk/maneuver/interval_burns.hpp"
#include "sk/orbit/synchronous.hpp"
#include "sk/sim/truth_run.hpp"
#include "sk/sim/slot_centre_forces.hpp"

namespace sk::sim::detail {

namespace {

constexpr double day = 86400.0;

bool is_north_south(const maneuver::Thruster& t) {
  return std::abs(t.direction_rtn.z()) >= std::abs(t.direction_rtn.y());
}

// May thruster j fire on the day of t under the schedule?
bool schedule_allows(const maneuver::OperationsSchedule& schedule, const Epoch& epoch,
                     const maneuver::Thruster& thruster, const Epoch& t) {
  const long d = static_cast<long>(std::floor((t - epoch) / day + 1e-9));
  switch (schedule.activity(d)) {
    case maneuver::DayActivity::any_burn: return true;
    case maneuver::DayActivity::north_south: return is_north_south(thruster);
    case maneuver::DayActivity::east_west: return !is_north_south(thruster);
    default: return false;
  }
}

struct Planning {
  const GeoScenario& scenario;
  const SlotFrame& frame;
  const Dynamics& nominal;  // the planner's model (nominal SRP)
  const geo::SlotCentreTables& tables;
  geo::SlotCentreEnvironment environment;
  geo::ConvexPlanner planner;

  Eigen::Vector2d spp_point(const Epoch& t) const {
    const double r = scenario.conventional.spp_radius;
    const double a = frame.right_ascension(t, nominal.ephemeris->sun(t));
    return Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
  }

  std::vector<geo::ShadowPhase> shadow = tables.shadow_phases();  // in time order

  // Is the interval [t, t + h] free of any penumbra or umbra at the slot centre (Table 4.8: no
  // eclipse firings)? The contacts are exact to 1 µs (sk/geo/slot_centre_tables).
  bool illuminated(const Epoch& t, double h) const {
    const auto it = std::lower_bound(shadow.begin(), shadow.end(), t,
                                     [](const geo::ShadowPhase& p, const Epoch& x) { return p.end < x; });
    return it == shadow.end() || it->begin >= t + h;
  }

  // The problem of one plan over [start, start + steps h] at the current mass.
  geo::ConvexProblem problem(const Epoch& start, int steps, const Vec6d& x0, double mass) const {
    const ConvexSettings& c = scenario.convex;
    geo::ConvexProblem p;
    p.start = start;
    p.step = c.step;
    p.steps = steps;
    p.constraint_enforcement_ratio = c.cer;
    p.initial_elements = x0;
    p.thrusters = scenario.thrusters;
    p.mass = mass;
    p.mean_elements = c.mean_elements;
    p.osculating_to_mean = [this](const Epoch& t) { return tables.osculating_to_mean(t); };
    p.polygon_sides = c.polygon_sides;
    p.window_weight = c.window_weight;
    p.target_weight = c.target_weight;
    auto e_centre = [this](const Epoch& t) {
      return scenario.convex.spp ? spp_point(t) : Eigen::Vector2d::Zero();
    };
    if (c.e_tolerance > 0.0) p.path.eccentricity = geo::CircleWindow{c.e_tolerance, e_centre};
    if (c.i_tolerance > 0.0) p.path.inclination = geo::CircleWindow{c.i_tolerance, {}};
    if (c.dn_window) p.path.delta_n = geo::ScalarWindow{c.dn_min, c.dn_max};
    if (c.dl_tolerance > 0.0) p.path.mean_longitude = geo::ScalarWindow{-c.dl_tolerance, c.dl_tolerance};
    if (c.final_e == FinalConstraint::fixed) p.final_targets.eccentricity = e_centre;
    if (c.final_e == FinalConstraint::window) p.final_window.eccentricity = geo::CircleWindow{c.final_e_tolerance, e_centre};
    if (c.final_i == FinalConstraint::fixed) p.final_targets.inclination = [](const Epoch&) { return Eigen::Vector2d::Zero(); };
    if (c.final_i == FinalConstraint::window) p.final_window.inclination = geo::CircleWindow{c.final_i_tolerance, {}};
    if (c.final_dl == FinalConstraint::fixed) p.final_targets.mean_longitude = 0.0;
    if (c.final_dl == FinalConstraint::window)
      p.final_window.mean_longitude = geo::ScalarWindow{-c.final_dl_tolerance, c.final_dl_tolerance};
    const Epoch epoch = scenario.epoch;
    p.allowed = [this, epoch, h = c.step](int j, const Epoch& t) {
      const auto& thruster = scenario.thrusters.thrusters[static_cast<std::size_t>(j)];
      if (!schedule_allows(scenario.schedule, epoch, thruster, t)) return false;
      return !scenario.convex.avoid_eclipse_firing || illuminated(t, h);
    };
    if (c.first_day_weight != 1.0) {
      // W_τ: prefer the first day of the plan on which firing is allowed.
      const double w = c.first_day_weight;
      const long first_burn_day = [&] {
        for (long d = 0; d < 60; ++d) {
          const Epoch t = start + static_cast<double>(d) * day;
          const long index = static_cast<long>(std::floor((t - epoch) / day + 1e-9));
          const auto a = scenario.schedule.activity(index);
          if (a != maneuver::DayActivity::none && a != maneuver::DayActivity::orbit_determination) return d;
        }
        return 0L;
      }();
      p.weight = [w, first_burn_day, steps_per_day = day / c.step](int, int k) {
        return static_cast<long>(std::floor(k / steps_per_day)) == first_burn_day ? w : 1.0;
      };
    }
    return p;
  }

  // A solved plan before it is accepted into the results.
  struct PlannedBurns {
    std::vector<maneuver::Burn> burns;
    int dropped = 0;                    // below the minimum on-time
    std::vector<std::string> warnings;  // constraints that needed slack
  };

  PlannedBurns plan(const geo::ConvexProblem& p) {
    const geo::ConvexSolution s = planner.solve(p, environment);
    if (s.status != optim::LpStatus::optimal)
      throw NumericalError("convex planner: the LP of the plan at " + p.start.to_iso() + " ended " +
                           optim::to_string(s.status));
    PlannedBurns out;
    for (const auto& slack : s.slacks)
      out.warnings.push_back("plan " + p.start.to_iso() + ": " + slack.constraint + " at node " +
                             std::to_string(slack.node) + " needed slack " + std::to_string(slack.value));
    maneuver::IntervalThrustProfile profile;
    profile.start = p.start;
    profile.step = p.step;
    profile.fraction = s.fraction;
    maneuver::ManeuverPlan plan = maneuver::burns_from_interval_thrust(profile, scenario.thrusters, p.mass);
    out.dropped = static_cast<int>(plan.dropped.size());
    out.burns = std::move(plan.burns);
    return out;
  }

  static std::vector<maneuver::Burn> accept(PlannedBurns planned, SimulationResults& out) {
    out.metrics.firings_dropped += planned.dropped;
    for (auto& w : planned.warnings) out.warnings.push_back(std::move(w));
    return std::move(planned.burns);
  }
};

int steps_for(double span, double h, int cer) {
  const long steps = std::lround(span / h);
  if (std::abs(static_cast<double>(steps) * h - span) > 1e-6 || steps % cer != 0)
    throw InputError("strategy.convex: the horizon (" + std::to_string(span) + " s) must be a multiple of step_s × cer");
  return static_cast<int>(steps);
}

}  // namespace

SimulationResults run_convex_simulation(const GeoScenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const ConvexSettings& c = scenario.convex;
  SimulationResults out = new_results(scenario, options);

  const double cycle = static_cast<double>(scenario.schedule.cycle_days()) * day;
  const double horizon = c.mode == ConvexMode::receding ? c.horizon : (c.mode == ConvexMode::split ? 9.0 * day : cycle);
  const double replan = c.mode == ConvexMode::receding ? c.replan_interval : cycle;
  if (c.mode != ConvexMode::split && (!(replan > 0.0) || replan > horizon + 1e-6))
    throw InputError(scenario.source, 0, "strategy.convex.replan_hours", "must be positive and at most the horizon");

  auto rotation = std::make_shared<const EarthRotation>(scenario.epoch - day, out.end + horizon + 2.0 * day,
                                                        EarthOrientationSource{});
  const SlotFrame frame(rotation, scenario.slot.longitude);
  const Dynamics nominal = make_dynamics(scenario, rotation);
  // SRP modelling error (§2.8): the truth's C_R scaled by one factor per run.
  const Dynamics truth_dynamics =
      make_dynamics(scenario, rotation, srp_scale_factor(scenario.errors, out.seed));

  // AT1/AT2 of Table 4.1, once per run.
  const geo::SlotCentreTables tables(slot_centre_forces(nominal, frame), scenario.epoch - day,
                                     out.end + horizon + day);
  Planning planning{scenario, frame, nominal, tables, {}, geo::ConvexPlanner{}};
  planning.environment.slot_right_ascension = [&frame](const Epoch& t) { return frame.slot_right_ascension(t); };
  planning.environment.perturbing_acceleration_rtn = [&tables](const Epoch& t) {
    return tables.perturbing_acceleration_rtn(t);
  };
  planning.environment.n_geo = era_rate;
  planning.environment.a_geo = std::cbrt(constants::gm_earth / (era_rate * era_rate));

  OrbitDetermination od(scenario.orbit_determination, out.seed);
  const Vec6d start_state = initial_state(scenario, frame, &tables,
                                          frame.right_ascension(scenario.epoch, nominal.ephemeris->sun(scenario.epoch)));
  TruthRun truth(scenario, options, frame, truth_dynamics, out, start_state);

  if (c.mode == ConvexMode::split) {
    // Table 4.5 "cvx": the conventional schedule, one LP per burn day. NS: mean i = 0 at the end
    // of the NS day (+ ns_target_delay − 1 day); EW: mean ΔL = 0 and e on the SPP circle
    // ew_cycle_duration after the EW day starts; each fires only on its day.
    const long total_days = static_cast<long>(std::ceil(scenario.duration / day - 1e-9));
    std::vector<long> od_days =
        scenario.schedule.run_days_with(maneuver::DayActivity::orbit_determination, total_days);
    od_days.push_back(total_days);
    for (std::size_t k = 0; k + 1 < od_days.size(); ++k) {
      const Epoch od_epoch = scenario.epoch + static_cast<double>(od_days[k]) * day;
      const Epoch segment_end = std::min(scenario.epoch + static_cast<double>(od_days[k + 1]) * day, out.end);
      const Vec6d x0 = orbit::to_vector(frame.elements(od_epoch, od.estimate(truth.state())));
      std::vector<maneuver::Burn> burns;
      for (long d = od_days[k] + 1; d < od_days[k + 1]; ++d) {
        const auto activity = scenario.schedule.activity(d);
        if (activity != maneuver::DayActivity::north_south && activity != maneuver::DayActivity::east_west) continue;
        const bool ns = activity == maneuver::DayActivity::north_south;
        const Epoch burn_day = scenario.epoch + static_cast<double>(d) * day;
        const Epoch target = burn_day + (ns ? scenario.conventional.ns_target_delay : scenario.conventional.ew_cycle_duration);
        geo::ConvexProblem p = planning.problem(od_epoch, steps_for(target - od_epoch, c.step, c.cer), x0, truth.mass());
        p.path = {};
        p.final_window = {};
        p.final_targets = {};
        if (ns) {
          p.final_targets.inclination = [](const Epoch&) { return Eigen::Vector2d::Zero(); };
        } else {
          p.final_targets.eccentricity = [&planning](const Epoch& t) { return planning.spp_point(t); };
          p.final_targets.mean_longitude = 0.0;
        }
        const auto& layout = scenario.thrusters;
        p.allowed = [&, ns, burn_day](int j, const Epoch& t) {
          const auto& name = layout.thrusters[static_cast<std::size_t>(j)].name;
          const bool usable = ns ? (name == "N" || (scenario.conventional.use_south_thruster && name == "S"))
                                 : (name == "E" || name == "W");
          return usable && t >= burn_day && t < burn_day + day - 1e-6;
        };
        Planning::PlannedBurns day_plan = planning.plan(p);
        if (ns && day_plan.burns.size() > 1) {
          // The burn day is longer than one orbit, so the orbit positions near its start come
          // again near its end, and the ℓ1 optimum may split the inclination impulse between the
          // two copies of the best direction to save the direction-mixing loss of the ZOH grid
          // (≤ 7.7e-4 of the impulse at 1,080 s): two pulses where the conventional plan has one.
          // Re-plan with firing allowed only around the first instant of the day at which the
          // slot is at the right ascension of the split solution's total Δi (eqs. 4.2–4.3).
          Eigen::Vector2d di = Eigen::Vector2d::Zero();
          for (const auto& burn : day_plan.burns) {
            const double alpha = frame.slot_right_ascension(burn.centre());
            di += burn.delta_v * Eigen::Vector2d(std::cos(alpha), std::sin(alpha));
          }
          const double alpha_star = std::atan2(di.y(), di.x());
          const double lag = geo::wrap_two_pi(alpha_star - frame.slot_right_ascension(burn_day)) / era_rate;
          const Epoch best = burn_day + lag;
          const auto day_allowed = p.allowed;
          p.allowed = [day_allowed, best, h = p.step](int j, const Epoch& t) {
            return day_allowed(j, t) && std::abs(t + 0.5 * h - best) < 1.5 * h;
          };
          day_plan = planning.plan(p);
        }
        for (const auto& b : Planning::accept(std::move(day_plan), out))
          if (b.start < segment_end) burns.push_back(b);
      }
      std::sort(burns.begin(), burns.end(), [](const auto& a, const auto& b) { return a.start < b.start; });
      truth.execute(burns, segment_end);
    }
  } else {
    const int steps = steps_for(horizon, c.step, c.cer);
    for (Epoch t = scenario.epoch; t < out.end - 1e-6;) {
      const Epoch until = std::min(t + replan, out.end);
      const Vec6d x0 = orbit::to_vector(frame.elements(t, od.estimate(truth.state())));
      std::vector<maneuver::Burn> burns;
      for (const auto& b : Planning::accept(planning.plan(planning.problem(t, steps, x0, truth.mass())), out)) {
        if (b.end() <= until + 1e-6) {
          burns.push_back(b);
        } else if (c.mode == ConvexMode::cycle && b.start < until) {
          out.warnings.push_back("burn at " + b.start.to_iso() + " runs past the end of its cycle and was not executed");
        }  // receding horizon: later burns are re-planned
      }
      truth.execute(burns, until);
      t = until;
    }
  }
  add_summary_warnings(scenario, out);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace sk::sim::detail
