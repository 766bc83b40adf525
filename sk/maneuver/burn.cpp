#include "sk/maneuver/burn.hpp"

#include <algorithm>
#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::maneuver {

std::string_view to_string(BurnPurpose purpose) {
  switch (purpose) {
    case BurnPurpose::north_south: return "NS";
    case BurnPurpose::east_west: return "EW";
    case BurnPurpose::collision_avoidance: return "CAM";
    case BurnPurpose::other: return "other";
  }
  return "other";
}

BurnPurpose station_keeping_purpose(const Thruster& thruster) {
  return acts_north_south(thruster.direction_rtn) ? BurnPurpose::north_south : BurnPurpose::east_west;
}

FiniteBurn to_finite_burn(const Burn& b) {
  FiniteBurn f;
  f.start = b.start;
  f.duration = b.duration;
  f.thrust = b.thrust;
  f.isp = b.isp;
  f.direction = b.direction_rtn;
  f.axes = ThrustAxes::RTN;
  return f;
}

std::vector<Burn> burns_remaining(const std::vector<Burn>& burns, const Epoch& from, const std::optional<Epoch>& to) {
  // 1 µs: a burn ending at `from` to the rounding of the epoch arithmetic is over.
  constexpr double over = 1e-6;
  std::vector<Burn> out;
  for (Burn b : burns) {
    if (b.end() <= from + over) continue;
    if (to && !(b.start < *to)) continue;
    if (b.start < from) {
      const double done = from - b.start;
      b.delta_v *= (b.duration - done) / b.duration;
      b.duration -= done;
      b.start = from;
    }
    out.push_back(b);
  }
  return out;
}

double burn_duration(double delta_v, double thrust, double mass, double isp, bool mass_depletion) {
  if (!mass_depletion) return mass * delta_v / thrust;
  const double exhaust_speed = isp * constants::standard_gravity;
  // −expm1 keeps full precision for the tiny Δv/c of station keeping.
  return mass * exhaust_speed / thrust * -std::expm1(-delta_v / exhaust_speed);
}

double propellant_mass(double duration, double thrust, double isp) {
  return thrust * duration / (isp * constants::standard_gravity);
}

std::optional<Burn> finite_burn_from_impulse(const ImpulsiveBurn& impulse,
                                             const ThrusterLayout& layout, double mass,
                                             bool mass_depletion) {
  if (!std::isfinite(impulse.delta_v) || impulse.delta_v < 0.0)
    throw InputError("impulse delta-v must be finite and non-negative, got " +
                     std::to_string(impulse.delta_v));
  if (impulse.thruster < 0 || impulse.thruster >= static_cast<int>(layout.thrusters.size()))
    throw InputError("impulse refers to thruster index " + std::to_string(impulse.thruster) +
                     " of layout '" + layout.name + "', which has " +
                     std::to_string(layout.thrusters.size()) + " thrusters");
  if (!(mass > 0.0) || !std::isfinite(mass))
    throw InputError("spacecraft mass must be positive, got " + std::to_string(mass));

  const Thruster& thruster = layout.thrusters[static_cast<std::size_t>(impulse.thruster)];
  const double duration =
      burn_duration(impulse.delta_v, thruster.thrust, mass, thruster.isp, mass_depletion);
  if (duration <= 0.0 || duration < thruster.min_on_time) return std::nullopt;

  Burn burn;
  burn.thruster = impulse.thruster;
  burn.thruster_name = thruster.name;
  burn.start = impulse.epoch - 0.5 * duration;
  burn.duration = duration;
  burn.thrust = thruster.thrust;
  burn.isp = thruster.isp;
  burn.direction_rtn = thruster.direction_rtn;
  burn.delta_v = impulse.delta_v;
  burn.purpose = impulse.purpose;
  return burn;
}

ManeuverPlan finite_plan_from_impulses(const std::vector<ImpulsiveBurn>& impulses,
                                       const ThrusterLayout& layout, double mass,
                                       bool mass_depletion) {
  std::vector<ImpulsiveBurn> ordered = impulses;
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const ImpulsiveBurn& a, const ImpulsiveBurn& b) { return a.epoch < b.epoch; });
  ManeuverPlan plan;
  double current_mass = mass;
  for (const ImpulsiveBurn& impulse : ordered) {
    auto burn = finite_burn_from_impulse(impulse, layout, current_mass, mass_depletion);
    if (!burn) {
      plan.dropped.push_back(impulse);
      continue;
    }
    if (!plan.burns.empty() && burn->start < plan.burns.back().end())
      throw Error("planned burns overlap: " + plan.burns.back().thruster_name + " burn ending " +
                  plan.burns.back().end().to_iso() + " and " + burn->thruster_name +
                  " burn starting " + burn->start.to_iso());
    if (mass_depletion) {
      const Thruster& t = layout.thrusters[static_cast<std::size_t>(burn->thruster)];
      current_mass -= propellant_mass(burn->duration, t.thrust, t.isp);
    }
    plan.burns.push_back(std::move(*burn));
  }
  return plan;
}

double finite_burn_realisation_error(double arc) {
  if (arc == 0.0) return 0.0;
  return (arc - 2.0 * std::sin(0.5 * arc)) / arc;
}

}  // namespace sk::maneuver
