#include "sk/geo/da_fop_burns.hpp"

#include <algorithm>
#include <cmath>

#include "sk/core/error.hpp"
#include "sk/dynamics/thrust.hpp"

namespace sk::geo {

std::vector<std::pair<double, double>> fop_on_windows(const FopConstants& k, const FopArc& arc) {
  std::vector<std::pair<double, double>> out;
  if (arc.trajectory.empty()) return out;
  bool on = fop_switching_function(k, arc.trajectory.front()) < 0.0;
  double start = arc.times.front();
  for (const FopSwitch& s : arc.switches) {
    if (on && !s.on) out.emplace_back(start, s.time);
    on = s.on;
    start = s.time;
  }
  if (on) out.emplace_back(start, arc.times.back());
  return out;
}

Vec14d fop_state_at(const SeedModel& m, const FopConstants& k, const FopArc& arc, double t) {
  if (arc.times.empty() || t < arc.times.front() - 1e-12 || t > arc.times.back() + 1e-12)
    throw InternalError("fop_state_at: time outside the arc");
  std::size_t i = static_cast<std::size_t>(std::upper_bound(arc.times.begin(), arc.times.end(), t) - arc.times.begin());
  i = i == 0 ? 0 : i - 1;
  if (i + 1 >= arc.times.size()) return arc.trajectory.back();
  double u = 0.0;  // the throttle of the segment [times[i], times[i + 1]]
  const double mid = 0.5 * (arc.times[i] + arc.times[i + 1]);
  for (const auto& w : fop_on_windows(k, arc))
    if (mid > w.first && mid < w.second) u = 1.0;
  const double h = t - arc.times[i];
  if (h == 0.0) return arc.trajectory[i];
  auto f = [&m, &k, u](double tt, const Vec14d& y) { return fop_derivative(m, k, tt, y, u); };
  return propagate::rkf78_step(f, arc.times[i], arc.trajectory[i], h);
}

maneuver::ManeuverPlan fop_burns(const SeedModel& m, const FopArc& arc, double mass, const FopSettings& s,
                                 const maneuver::Thruster& thruster, int thruster_index, double piece_duration) {
  if (!(piece_duration > 0.0)) throw InputError("DA planner: the burn pieces must be positive");
  const FopConstants k = fop_constants(m, mass, s);
  auto direction_gcrf = [&](double t, const Vec14d& z) {
    const Vec3d alpha = -fop_primer(z).normalized();
    return seed_local_to_gcrf(m, t, z.head<6>(), alpha);
  };
  maneuver::ManeuverPlan out;
  for (const auto& w : fop_on_windows(k, arc)) {
    const double length = (w.second - w.first) * m.time_unit();
    const int n = std::max(1, static_cast<int>(std::ceil(length / piece_duration - 1e-9)));
    const double piece = length / n;
    for (int j = 0; j < n; ++j) {
      const double ta = w.first + j * piece / m.time_unit();
      const double tb = ta + piece / m.time_unit();
      const double tm = 0.5 * (ta + tb);
      const Vec14d za = fop_state_at(m, k, arc, ta), zm = fop_state_at(m, k, arc, tm), zb = fop_state_at(m, k, arc, tb);
      const Vec3d mean = (direction_gcrf(ta, za) + 4.0 * direction_gcrf(tm, zm) + direction_gcrf(tb, zb)) / 6.0;
      const Vec6d mid_gcrf = seed_to_gcrf(m, tm, zm.head<6>());
      const Vec3d rtn = rtn_to_inertial(Vec3d(mid_gcrf.head<3>()), Vec3d(mid_gcrf.tail<3>())).transpose() * mean;
      maneuver::Burn b;
      b.thruster = thruster_index;
      b.thruster_name = "steered";  // the layout's thruster, pointed per piece
      b.isp = thruster.isp;
      b.thrust = s.thrust;
      b.start = m.epoch(ta);
      b.duration = piece;
      b.direction_rtn = rtn.normalized();
      // Δv of the piece at the running mass: c ln(m_a/m_b) (m in units of the arc's initial mass).
      b.delta_v = k.exhaust_velocity * m.velocity_unit() * std::log(za[6] / zb[6]);
      b.purpose = maneuver::acts_north_south(b.direction_rtn) ? maneuver::BurnPurpose::north_south
                                                              : maneuver::BurnPurpose::east_west;
      if (b.duration < thruster.min_on_time) {
        out.dropped.push_back({thruster_index, b.centre(), b.delta_v, b.purpose});
        continue;
      }
      out.burns.push_back(b);
    }
  }
  return out;
}

}  // namespace sk::geo
