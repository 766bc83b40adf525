#include "sk/cam/avoidance.hpp"

#include <cmath>

#include "sk/cam/geo_cam.hpp"
#include "sk/cam/grid.hpp"
#include "sk/conjunction/probability2d.hpp"
#include "sk/core/error.hpp"

namespace sk::cam {

namespace {

// A continuous profile sampled at equally spaced times → contiguous constant-direction burns.
struct ProfilePoint {
  double t_s;
  Vec3d a_rtn;
};

std::vector<maneuver::Burn> burns_from_profile(const AvoidanceRequest& q, const std::vector<ProfilePoint>& prof) {
  std::vector<maneuver::Burn> out;
  const double t0 = prof.front().t_s, t1 = prof.back().t_s;
  const int segments = std::max(1, static_cast<int>(std::ceil((t1 - t0) / q.burn_segment_s - 1e-9)));
  const double dt = (t1 - t0) / segments;
  const double step = (t1 - t0) / static_cast<double>(prof.size() - 1);
  for (int k = 0; k < segments; ++k) {
    // Mean acceleration over the segment by the trapezoidal rule on the samples inside it.
    const double a = t0 + k * dt, b = a + dt;
    Vec3d sum = Vec3d::Zero();
    double w = 0.0;
    for (std::size_t i = 0; i + 1 < prof.size(); ++i) {
      const double lo = std::max(a, prof[i].t_s), hi = std::min(b, prof[i + 1].t_s);
      if (hi <= lo) continue;
      const double u0 = (lo - prof[i].t_s) / step, u1 = (hi - prof[i].t_s) / step;
      const Vec3d p0 = (1 - u0) * prof[i].a_rtn + u0 * prof[i + 1].a_rtn;
      const Vec3d p1 = (1 - u1) * prof[i].a_rtn + u1 * prof[i + 1].a_rtn;
      sum += 0.5 * (p0 + p1) * (hi - lo);
      w += hi - lo;
    }
    const Vec3d mean = sum / w;
    if (!(mean.norm() > 1e-12)) continue;
    maneuver::Burn burn;
    burn.thruster = q.thruster;
    burn.thruster_name = q.thruster_name;
    burn.start = q.tca + a;
    burn.duration = dt;
    burn.thrust = q.mass_kg * mean.norm();
    burn.isp = q.isp;
    burn.direction_rtn = mean.normalized();
    burn.delta_v = mean.norm() * dt;
    burn.purpose = maneuver::BurnPurpose::collision_avoidance;
    out.push_back(burn);
  }
  return out;
}

void check_request(const AvoidanceRequest& q) {
  if (q.method != "geo" && q.method != "ptpm" && q.method != "ptom") {
    throw InputError("", 0, "method", "unknown avoidance method '" + q.method + "' (choose geo, ptpm or ptom)");
  }
  if (!(q.mass_kg > 0.0) || !std::isfinite(q.mass_kg)) throw InputError("", 0, "mass", "the mass must be positive");
  if (!(q.max_acceleration > 0.0) || !std::isfinite(q.max_acceleration)) {
    throw InputError("", 0, "max_acceleration", "the thrust limit must be a positive acceleration");
  }
  if (!(q.burn_segment_s >= 1.0) || !std::isfinite(q.burn_segment_s)) {
    throw InputError("", 0, "burn_segment_s", "the burn segment must be at least 1 s");
  }
  if (!q.geometry.r_primary.allFinite() || !q.geometry.v_primary.allFinite() || !q.geometry.r_secondary.allFinite() ||
      !q.geometry.v_secondary.allFinite() || !std::isfinite(q.sidereal_angle_tca) || !std::isfinite(q.slot_longitude_rad)) {
    throw InputError("", 0, "geometry", "non-finite state or angle in the avoidance request");
  }
}

}  // namespace

AvoidanceDesign design_avoidance(const AvoidanceRequest& q) {
  check_request(q);
  const CamProblem p = make_problem(q.geometry, q.pc_limit);
  AvoidanceDesign d;
  d.method = q.method;
  std::vector<ProfilePoint> prof;
  Vec6d state_tca;
  double t1 = 0.0, t2 = 0.0;
  if (q.method == "geo") {
    GeoModel m;
    m.theta_tca = q.sidereal_angle_tca;
    GeoCamCase c = make_geo_case(p, m, q.slot_longitude_rad, q.window_rad);
    if (q.target) {
      c.target = *q.target;
      c.target(0) /= m.length_unit();
      c.target_kind = "given";
    }
    std::vector<double> d1 = q.dtheta1, d2 = q.dtheta2;
    for (auto* v : {&d1, &d2}) {
      if (v->empty()) *v = {0.5 * constants::two_pi, constants::two_pi, 1.5 * constants::two_pi, 2.0 * constants::two_pi};
    }
    const GeoGridResult g = run_geo_grid(c, d1, d2);
    if (g.best < 0) throw NumericalError("design_avoidance (geo): no grid point met the constraint");
    const GeoCamSolution& s = g.points[g.best];
    const int n = std::max(2, static_cast<int>(std::ceil((s.timing.t1_s + s.timing.t2_s) / q.burn_segment_s)) * 4 + 1);
    for (const GeoSample& x : sample_geo_cam(c, s, n)) prof.push_back({x.t_s, x.a_rtn});
    d.feasible = s.constraint_met;
    d.station_keeping_alone = s.sk_only;
    d.dv_mps = s.dv_mps;
    d.smd_design = s.smd_tca;
    d.box_violated = s.box_violated;
    state_tca = s.state_tca;
    t1 = s.timing.t1_s;
    t2 = s.timing.t2_s;
  } else {
    GridOptions o;
    o.method = q.method;
    if (!q.dtheta1.empty()) o.dtheta1 = q.dtheta1;
    if (!q.dtheta2.empty()) o.dtheta2 = q.dtheta2;
    const GridResult g = run_grid(p, o);
    if (g.best < 0) throw NumericalError("design_avoidance (" + q.method + "): no grid point met the constraint");
    const EnergyOptimalSolution& s = g.points[g.best];
    const int n = std::max(2, static_cast<int>(std::ceil((s.timing.t1_s + s.timing.t2_s) / q.burn_segment_s)) * 4 + 1);
    for (const ThrustSample& x : sample_thrust(p, s, n)) prof.push_back({x.t_s, x.a_rtn});
    d.feasible = s.constraint_met;
    d.dv_mps = s.dv_mps;
    d.smd_design = s.smd_tca;
    state_tca = s.state_tca;
    t1 = s.timing.t1_s;
    t2 = s.timing.t2_s;
  }
  for (const ProfilePoint& x : prof) d.peak_acceleration_mps2 = std::max(d.peak_acceleration_mps2, x.a_rtn.norm());
  d.exceeds_thrust_limit = d.peak_acceleration_mps2 > q.max_acceleration;
  if (d.exceeds_thrust_limit) {
    d.warnings.push_back("the energy-optimal profile peaks above the thrust limit; a fuel-optimal form is needed");
  }
  d.start = q.tca - t1;
  d.end = q.tca + t2;
  d.burns = burns_from_profile(q, prof);
  for (const maneuver::Burn& b : d.burns) d.burns_dv_mps += b.delta_v;
  const AfterAssessment after = assess_after(p, state_tca);
  d.state_tca = state_tca;
  d.smd_after = after.smd;
  d.pc_after = after.pc_chan;
  d.tca_shift_s = after.tca_shift_s;
  return d;
}

}  // namespace sk::cam
