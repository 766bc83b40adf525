// The GEO EOE model of Dani 2022 §2.6 (sk/cam/eoe.hpp, sk/cam/geo_model.hpp), each against a truth
// from outside it: the conversion against sk/orbit's Broucke–Cefola equinoctial elements, the
// degree-2 field against sk/env's spherical-harmonic recursion, B at the station-keeping point
// against the closed-form near-GEO Gauss equations, D's longitude acceleration against Soop 1994's
// J22 formula, the exact Gauss rates against Cartesian integration, the 12×12 STM against finite
// differences of the state–costate flow, and the linear model against the nonlinear one over a day.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geo_case.hpp"
#include "sk/cam/eoe.hpp"
#include "sk/cam/geo_model.hpp"
#include "sk/conjunction/encounter.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/frames.hpp"
#include "sk/env/gravity_harmonics.hpp"
#include "sk/env/gravity_model.hpp"
#include "sk/orbit/equinoctial.hpp"

namespace sk::cam {
namespace {

GeoModel model() {
  GeoModel m;
  m.theta_tca = 1.234;
  return m;
}

Vec6d primary_normalised(const GeoModel& m) {
  Vec6d rv;
  rv << test::geo_r_primary() / m.length_unit(), test::geo_v_primary() / m.velocity_unit();
  return rv;
}

TEST(CamGeoModel, EoeMatchesBrouckeCefolaAndRoundTrips) {
  const GeoModel m = model();
  const Vec6d rv = primary_normalised(m);
  const Vec6d x = cartesian_to_eoe<double>(rv, m.theta(0.3), m.mu_normalised());
  orbit::CartesianState<double> s;
  s.r = rv.head<3>();
  s.v = rv.tail<3>();
  const orbit::Equinoctial eq = orbit::cartesian_to_equinoctial(s, m.mu_normalised(), 1);
  // Same elements to round-off (e_x = k, e_y = h, i_x = q, i_y = p, l = λ − Θ).
  EXPECT_NEAR(x(0), eq.a, 1e-14);
  EXPECT_NEAR(x(1), eq.k, 1e-14);
  EXPECT_NEAR(x(2), eq.h, 1e-14);
  EXPECT_NEAR(x(3), eq.q, 1e-14);
  EXPECT_NEAR(x(4), eq.p, 1e-14);
  EXPECT_NEAR(std::remainder(x(5) - (eq.mean_longitude - m.theta(0.3)), constants::two_pi), 0.0, 1e-13);
  // Table 4.2 (primary): a = 42 165 km, e = 4.4556e-5; the corrected state of the digest gives
  // a = 42 167 km and e = 4.8e-5 (§4.2).
  EXPECT_NEAR(x(0) * m.length_unit() / 1e3, 42167.0, 1.0);
  EXPECT_NEAR(std::hypot(x(1), x(2)), 4.8e-5, 0.1e-5);
  const Vec6d back = eoe_to_cartesian<double>(x, m.theta(0.3), m.mu_normalised());
  EXPECT_LT((back.head<3>() - rv.head<3>()).norm() * m.length_unit(), 1e-6);    // m
  EXPECT_LT((back.tail<3>() - rv.tail<3>()).norm() * m.velocity_unit(), 1e-9);  // m/s
}

TEST(CamGeoModel, DegreeTwoFieldMatchesSphericalHarmonics) {
  // A field with only C20, C22, S22 (fully normalised as sk/env stores them) from the model's J2, J22, λ22.
  GeoModel m = model();
  m.mu = constants::gm_earth;
  GravityModel gm("degree-2", m.mu, m.earth_radius_m, "tide-free", 2, 2);
  gm.set(2, 0, -m.j2 / normalisation_factor(2, 0), 0.0);
  gm.set(2, 2, m.j22 * std::cos(2 * m.lambda22_rad) / normalisation_factor(2, 2),
         m.j22 * std::sin(2 * m.lambda22_rad) / normalisation_factor(2, 2));
  const SphericalHarmonicGravity field(gm, 2, 2);
  const double t = 0.7;
  for (const Vec3d& r : {test::geo_r_primary(), Vec3d(7000e3, -2000e3, 3000e3), Vec3d(-30000e3, 5000e3, -20000e3)}) {
    const Vec3d a = geo_perturbation(m, r / m.length_unit(), t) * m.acceleration_unit();
    const Mat3d rot = rotation_z(m.theta(t));
    const Vec3d ref = rot.transpose() * field.perturbation_acceleration<double>(Vec3d(rot * r));
    EXPECT_LT((a - ref).norm(), 1e-12 * ref.norm()) << r.transpose();
  }
}

TEST(CamGeoModel, InputMatrixAtTheSlotIsTheNearGeoGaussForm) {
  // At x_sk (e = 0, i = 0) the exact Gauss rates reduce to the digest's §2.5c closed forms with
  // s the right ascension of the point, n and V = n a its mean motion and speed.
  const GeoModel m = model();
  Vec6d x_sk;
  x_sk << 1.0, 0, 0, 0, 0, 358.61 * constants::deg;
  for (double t : {0.0, 1.0, 2.5, 4.0}) {
    const Mat63d b = eoe_input_matrix(m, x_sk, t);
    const double s = x_sk(5) + m.theta(t);
    const double n = std::sqrt(m.mu_normalised()), v = n;  // a = 1
    Mat63d ref = Mat63d::Zero();  // columns: a_r, a_t, a_n
    ref(0, 1) = 2.0 / n;
    ref(1, 0) = std::sin(s) / v;
    ref(1, 1) = 2.0 * std::cos(s) / v;
    ref(2, 0) = -std::cos(s) / v;
    ref(2, 1) = 2.0 * std::sin(s) / v;
    ref(3, 2) = std::cos(s) / (2.0 * v);
    ref(4, 2) = std::sin(s) / (2.0 * v);
    ref(5, 0) = -2.0 / v;
    EXPECT_LT((b - ref).cwiseAbs().maxCoeff(), 1e-12) << "t = " << t << "\n" << b;
  }
}

TEST(CamGeoModel, DriftOfTheLinearModelGivesSoopLongitudeAcceleration) {
  // l̈ = −(3/2)(n/a) D_a against Soop 1994 Eq. 4.13: 18 ω⊕² (R⊕/a)² J22 sin 2(l − λ22).
  const GeoModel m = model();
  for (double lon_deg : {358.61, 75.0, 120.0, -100.0}) {
    Vec6d x_sk;
    x_sk << 1.0, 0, 0, 0, 0, lon_deg * constants::deg;
    const GeoLinearModel lm = geo_linear_model(m, x_sk, 0.4);
    const double n = std::sqrt(m.mu_normalised());  // a = 1
    const double lddot = -1.5 * n * lm.d(0);  // the Keplerian ∂l̇/∂a of Soop's derivation
    const double re = m.earth_radius_m / m.length_unit();
    // A's ∂l̇/∂a adds the radial terms of the field through l̇ = −2 a_r/V: l̇_J2 = 3 n J2 (R/a)² and
    // l̇_22 = 18 n J22 (R/a)² cos 2(l − λ22), both ∝ a^−3.5, so that
    // A_la = −(3/2)(n/a)(1 + 7 J2 (R/a)² + 42 J22 (R/a)² cos 2(l − λ22)).
    const double radial = 7.0 * m.j2 * re * re + 42.0 * m.j22 * re * re * std::cos(2.0 * (x_sk(5) - m.lambda22_rad));
    EXPECT_NEAR(lm.a(5, 0) / (-1.5 * n) - 1.0, radial, 1e-9);
    const double soop = 18.0 * re * re * m.j22 * std::sin(2.0 * (x_sk(5) - m.lambda22_rad));
    EXPECT_NEAR(lddot, soop, 1e-9 * std::abs(soop) + 1e-16) << lon_deg;
    // J2 adds no along-track force on the equator: the a-drift is J22's alone, and constant in time.
    EXPECT_NEAR(geo_linear_model(m, x_sk, 3.0).d(0), lm.d(0), 1e-15);
  }
}

TEST(CamGeoModel, GaussRatesMatchCartesianIntegration) {
  // One sidereal day with an RTN thrust of 1e-5 m/s² (radial, along-track, normal), in the EOE model
  // and in Cartesian coordinates with the same field.
  const GeoModel m = model();
  const Vec6d rv0 = primary_normalised(m);
  const Vec6d x0 = cartesian_to_eoe<double>(rv0, m.theta(0.0), m.mu_normalised());
  const Vec3d a_rtn = Vec3d(0.4e-5, 1e-5, -0.7e-5) / m.acceleration_unit();
  const double t1 = constants::two_pi;
  const Vec6d x1 = propagate_eoe(m, x0, 0.0, t1, [&](double, const Vec6d&) { return a_rtn; });
  const double mu = m.mu_normalised();
  const auto f = [&](double t, const Vec6d& y) {
    Vec6d d;
    const Vec3d r = y.head<3>();
    d.head<3>() = y.tail<3>();
    d.tail<3>() = -mu * r / std::pow(r.norm(), 3) + geo_perturbation(m, r, t) +
                  conjunction::rtn_to_inertial(r, y.tail<3>()) * a_rtn;
    return d;
  };
  const Vec6d y1 = integrate<Vec6d>(f, 0.0, rv0, t1, cam_integration_settings());
  const Vec6d from_eoe = eoe_to_cartesian<double>(x1, m.theta(t1), mu);
  // Both integrations at 1e-12 of a 42 000 km orbit: agreement well below a millimetre.
  EXPECT_LT((from_eoe.head<3>() - y1.head<3>()).norm() * m.length_unit(), 1e-3);
}

TEST(CamGeoModel, StmIsTheDerivativeOfTheStateCostateFlow) {
  // The flow of the linear model is affine, so central differences of it equal its STM up to the
  // integration tolerance (1e-12): agreement to 1e-8 of the largest entry per column.
  const GeoModel m = model();
  Vec6d x_sk;
  x_sk << 1.0, 0, 0, 0, 0, 358.61 * constants::deg;
  Vec12d y0;
  y0 << 2e-5, 3e-5, -1e-5, 2e-4, -1e-4, 1e-3, 1e-5, -2e-5, 3e-5, 1e-5, 2e-5, -1e-5;
  const double t0 = -0.5, t1 = constants::two_pi;  // a day across TCA
  const GeoArc arc = propagate_geo_arc(m, x_sk, y0, t0, t1, true);
  for (int j = 0; j < 12; ++j) {
    const double h = 1e-3;
    Vec12d yp = y0, ym = y0;
    yp(j) += h;
    ym(j) -= h;
    const Vec12d col = (propagate_geo_arc(m, x_sk, yp, t0, t1, false).y - propagate_geo_arc(m, x_sk, ym, t0, t1, false).y) / (2 * h);
    const double scale = std::max(1.0, arc.stm.col(j).norm());
    EXPECT_LT((col - arc.stm.col(j)).norm(), 1e-8 * scale) << "column " << j;
  }
  // The dedicated STM integration agrees with the one carried along the flow.
  const std::vector<Mat12d> stms = geo_stm_at(m, x_sk, t0, {1.0, t1});
  EXPECT_LT((stms[1] - arc.stm).norm(), 1e-9 * arc.stm.norm());
  // Structure of Dani 2022 Eq. 4.14 (corrected): the costate block does not see the state.
  const double lower_left = arc.stm.bottomLeftCorner<6, 6>().norm();
  EXPECT_LT(lower_left, 1e-14);
}

TEST(CamGeoModel, LinearModelAgainstNonlinearOverADay) {
  // From the thesis primary (δa ≈ 3 km, e ≈ 5e-5, i ≈ 0.08° off the slot point) with an
  // energy-optimal control of the linear flow flown open loop in the nonlinear model: the
  // difference is the model's second-order error. Expected scale: (15/8) n (δa/a)² t ≈ 1e-8 rad
  // and the e·i cross terms ~1e-8; bound 100 m of position after one sidereal day.
  const GeoModel m = model();
  Vec6d x_sk;
  x_sk << 1.0, 0, 0, 0, 0, 0.0;
  const Vec6d x0 = cartesian_to_eoe<double>(primary_normalised(m), m.theta(0.0), m.mu_normalised());
  x_sk(5) = x0(5);
  Vec12d y0 = Vec12d::Zero();
  y0.head<6>() = eoe_difference(x0, x_sk);
  y0.tail<6>() << 1e-6, 2e-6, -1e-6, 3e-6, 1e-6, 2e-7;  // |a_c| ~ 1e-6 m/s²
  const double t1 = constants::two_pi;
  const auto lin = [&](double t) {
    return propagate_geo_arc(m, x_sk, y0, 0.0, t, false).y;
  };
  const Vec12d y1 = lin(t1);
  // The control of the linear flow, tabulated and interpolated for the nonlinear run.
  std::vector<double> ts;
  for (int i = 0; i <= 400; ++i) ts.push_back(t1 * i / 400.0);
  const std::vector<Vec12d> ys = sample_geo_arc(m, x_sk, y0, 0.0, t1, ts);
  std::vector<Vec3d> us;
  for (std::size_t i = 0; i < ts.size(); ++i) us.push_back(-geo_linear_model(m, x_sk, ts[i]).b.transpose() * ys[i].tail<6>());
  const auto u_of = [&](double t, const Vec6d&) {
    const double s = std::clamp(t / t1 * 400.0, 0.0, 400.0 - 1e-9);
    const int i = static_cast<int>(s);
    return Vec3d((1 - (s - i)) * us[i] + (s - i) * us[i + 1]);
  };
  const Vec6d xn = propagate_eoe(m, x0, 0.0, t1, u_of);
  const Vec6d xl = x_sk + y1.head<6>();
  const double du = m.length_unit();
  const double gap = (eoe_to_cartesian<double>(xn, m.theta(t1), 1.0).head<3>() -
                      eoe_to_cartesian<double>(xl, m.theta(t1), 1.0).head<3>()).norm() * du;
  const double moved = (eoe_to_cartesian<double>(xl, m.theta(t1), 1.0).head<3>() -
                        eoe_to_cartesian<double>(Vec6d(x_sk + propagate_geo_arc(m, x_sk, Vec12d(Vec12d::Zero()), 0, t1, false).y.head<6>()),
                                                 m.theta(t1), 1.0).head<3>()).norm() * du;
  RecordProperty("linear_vs_nonlinear_day_m", std::to_string(gap));
  std::printf("linear vs nonlinear EOE after one sidereal day: %.3f m (control moved the satellite %.1f m)\n", gap, moved);
  EXPECT_LT(gap, 100.0);
  EXPECT_GT(moved, 1000.0);  // the control did something measurable
}

}  // namespace
}  // namespace sk::cam
