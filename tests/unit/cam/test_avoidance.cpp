// The planner hook (sk/cam/avoidance.hpp): the design comes back as contiguous constant-direction
// burns whose Δv adds up to the continuous design's, and flying those burns — in a model the
// design did not use for the GEO case (the nonlinear EOE model, from the nonlinear back-propagation
// of the CDM state), in two-body motion for LEO — reproduces the designed TCA state and the SMD.
#include <gtest/gtest.h>

#include <cstdio>

#include "geo_case.hpp"
#include "leo_event1.hpp"
#include "sk/cam/avoidance.hpp"
#include "sk/cam/eoe.hpp"
#include "sk/cam/geo_model.hpp"
#include "sk/cam/problem.hpp"
#include "sk/conjunction/encounter.hpp"
#include "sk/conjunction/two_body.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::cam {
namespace {

void expect_contiguous_cam_burns(const AvoidanceDesign& d, double mass) {
  ASSERT_FALSE(d.burns.empty());
  EXPECT_NEAR(d.burns.front().start - d.start, 0.0, 1e-6);
  EXPECT_NEAR(d.burns.back().end() - d.end, 0.0, 1e-6);
  for (std::size_t k = 0; k < d.burns.size(); ++k) {
    const maneuver::Burn& b = d.burns[k];
    EXPECT_EQ(b.purpose, maneuver::BurnPurpose::collision_avoidance);
    EXPECT_NEAR(b.direction_rtn.norm(), 1.0, 1e-12);
    EXPECT_NEAR(b.thrust / mass * b.duration, b.delta_v, 1e-12 * (1.0 + b.delta_v));
    if (k > 0) {
      EXPECT_NEAR(b.start - d.burns[k - 1].end(), 0.0, 1e-6);
    }
  }
  // Segment means: Σ|mean a|Δt ≤ ∫|a|dt, within 0.5 % for a profile smooth on the segment scale; the
  // means are trapezoidal sums on four samples per segment, whose O(Δt²) error (≈ (nΔt)²/48 ≈ 3e-5 for
  // 600 s in GEO) can lift the sum just above the integral: 1e-4 allowed.
  EXPECT_LE(d.burns_dv_mps, d.dv_mps * (1.0 + 1e-4));
  EXPECT_GT(d.burns_dv_mps, 0.995 * d.dv_mps);
}

// The burns as a piecewise-constant RTN acceleration (m/s²) at time t from TCA.
Vec3d burn_acceleration(const AvoidanceDesign& d, const Epoch& tca, double t, double mass) {
  for (const maneuver::Burn& b : d.burns) {
    const double s = (tca + t) - b.start;
    if (s >= 0.0 && s < b.duration) return b.direction_rtn * b.thrust / mass;
  }
  return Vec3d::Zero();
}

TEST(CamAvoidance, GeoDesignAsBurnsFliesIntoTheDesign) {
  AvoidanceRequest q;
  q.tca = Epoch::parse("2026-12-20T21:18:36.000");
  q.geometry = test::geo_case_geometry();
  q.mass_kg = 2000.0;
  q.method = "geo";
  q.slot_longitude_rad = 358.61 * constants::deg;
  GeoModel m;
  Vec6d rv;
  rv << q.geometry.r_primary / m.length_unit(), q.geometry.v_primary / m.velocity_unit();
  q.sidereal_angle_tca = cartesian_to_eoe<double>(rv, 0.0, m.mu_normalised())(5) - 358.66 * constants::deg;
  q.dtheta1 = {constants::two_pi, 2 * constants::two_pi};
  q.dtheta2 = {constants::two_pi, 2 * constants::two_pi};
  const AvoidanceDesign d = design_avoidance(q);
  EXPECT_TRUE(d.feasible);
  EXPECT_TRUE(d.station_keeping_alone);
  EXPECT_FALSE(d.exceeds_thrust_limit);  // a 6.7e-5 m/s² thruster covers this SK+CAM profile
  EXPECT_LT(d.pc_after, q.pc_limit);
  expect_contiguous_cam_burns(d, q.mass_kg);
  // Fly the burns in the nonlinear EOE model from the nonlinear back-propagation of the CDM state.
  m.theta_tca = q.sidereal_angle_tca;
  const Vec6d x_ca = cartesian_to_eoe<double>(rv, m.theta(0.0), m.mu_normalised());
  const double t0 = (d.start - q.tca) / m.time_unit();
  const Vec6d x0 = propagate_eoe(m, x_ca, 0.0, t0, nullptr);
  const auto thrust = [&](double t, const Vec6d&) {
    return Vec3d(burn_acceleration(d, q.tca, t * m.time_unit(), q.mass_kg) / m.acceleration_unit());
  };
  const Vec6d x1 = propagate_eoe(m, x0, t0, 0.0, thrust);
  const Vec3d r1 = eoe_to_cartesian<double>(x1, m.theta(0.0), m.mu_normalised()).head<3>() * m.length_unit();
  const double gap = (r1 - d.state_tca.head<3>()).norm();
  std::printf("geo: dv %.4f m/s in %zu burns (%.4f m/s); burns flown nonlinearly end %.1f m from the designed TCA state\n",
              d.dv_mps, d.burns.size(), d.burns_dv_mps, gap);
  // The design moved the TCA point by tens of km; the burns, the nonlinear model and the 600 s
  // segmentation together stay within 1 km of it (the linear model's own error is ~2 m a day).
  EXPECT_LT(gap, 1000.0);
  EXPECT_GT((d.state_tca.head<3>() - q.geometry.r_primary).norm(), 10e3);
}

TEST(CamAvoidance, LeoPtpmAsBurnsReachesTheEllipse) {
  AvoidanceRequest q;
  q.tca = Epoch::parse("2026-12-20T12:00:00.000");
  q.geometry = test::leo_event1();
  q.mass_kg = 500.0;
  q.method = "ptpm";
  q.max_acceleration = 1.5e-5;
  q.dtheta1 = {1.25 * constants::two_pi};
  q.dtheta2 = {0.25 * constants::two_pi};
  q.burn_segment_s = 30.0;
  const AvoidanceDesign d = design_avoidance(q);
  EXPECT_TRUE(d.feasible);
  expect_contiguous_cam_burns(d, q.mass_kg);
  // Pc at the recomputed TCA: the limit (the design's SMD̄ to 1 %, Chan's Pc then within ~5 %).
  EXPECT_NEAR(d.pc_after / q.pc_limit, 1.0, 0.05);
  // Two-body flight of the burns from the two-body back-propagation of the CDM state.
  Vec6d x;
  x << q.geometry.r_primary, q.geometry.v_primary;
  x = conjunction::propagate_two_body(x, d.start - q.tca);
  const double mu = 3.986004415e14;
  const auto f = [&](double t, const Vec6d& y) {
    Vec6d dy;
    const Vec3d r = y.head<3>(), v = y.tail<3>();
    dy.head<3>() = v;
    dy.tail<3>() = -mu * r / std::pow(r.norm(), 3) +
                   conjunction::rtn_to_inertial(r, v) * burn_acceleration(d, q.tca, t, q.mass_kg);
    return dy;
  };
  propagate::AdaptiveSettings st;
  st.abs_tol = 1e-6;
  st.rel_tol = 1e-13;
  st.initial_step = 1.0;
  st.max_step = 10.0;  // below the 30 s burns: the integrator sees every edge
  const Vec6d y = integrate<Vec6d>(f, d.start - q.tca, x, 0.0, st);
  const CamProblem p = make_problem(q.geometry, q.pc_limit);
  const double smd = smd_of_position(p, y.head<3>());
  std::printf("leo: dv %.4f m/s in %zu burns; SMD of the flown burns %.3f (target %.3f)\n", d.dv_mps, d.burns.size(),
              smd, p.smd_target);
  EXPECT_NEAR(smd / p.smd_target, 1.0, 0.02);
}

TEST(CamAvoidance, RefusesBadRequests) {
  AvoidanceRequest q;
  q.geometry = test::leo_event1();
  q.method = "impulsive";
  EXPECT_THROW(
      {
        try {
          design_avoidance(q);
        } catch (const InputError& e) {
          EXPECT_EQ(e.key(), "method");
          throw;
        }
      },
      InputError);
  q.method = "ptpm";
  q.mass_kg = std::nan("");
  EXPECT_THROW(design_avoidance(q), InputError);
  q.mass_kg = 100.0;
  q.burn_segment_s = 0.0;
  EXPECT_THROW(design_avoidance(q), InputError);
  q.burn_segment_s = 60.0;
  q.geometry.r_primary(0) = std::nan("");
  EXPECT_THROW(design_avoidance(q), InputError);
  // A LEO primary for the GEO method.
  q.geometry = test::leo_event1();
  q.method = "geo";
  EXPECT_THROW(design_avoidance(q), InputError);
}

}  // namespace
}  // namespace sk::cam
