// de Bruijn 2017 §2.3.4 (digest §2.6): accuracy of the discrete LTV model against the truth propagator.
// Monte Carlo over random initial synchronous elements in the ranges (2.17) with Δa ∈ [−500, 500] m,
// random epochs in 2010, slot 19.2°E; the LTV prediction (B and u_d at the slot centre) and the truth
// (Cowell, 10×10 gravity, Sun, Moon, SRP with eclipses) are compared after 1 and 7 days, the element
// errors mapped to radial/along-track/normal metres with eq. (2.43). The thesis reports (no tables):
//  1. steps below about 3,000 s do not improve the accuracy,
//  2. for such steps the error grows roughly linearly (7-day ≈ 7 × 1-day),
//  3. the errors are acceptable for station keeping — compared with the OD-only prediction
//     uncertainty after a week, 400 m (R), 4,000 m (T), 1,800 m (N) [Wauthier].
//
// Analytic error model (the bands of checks 2 and 4 come from it, not from the measured values).
// The LTV model evaluates the perturbing acceleration at the slot centre (Assumptions 2.2/2.3), so it
// lacks every secular effect that needs the satellite's offset from the centre. The three largest:
//  (a) the rotation of the inclination vector (nodal regression) and (b) of the eccentricity vector
//      (apsidal advance) of a near-equatorial, near-circular orbit, both at the rate
//        ω = (3/2) n J2 (R/a)² + Σ_{Sun, Moon} (3/4) (μ_b/d_b³)/n · (1 − (3/2) sin² i_b)
//      (J2: the classical secular rates, Ω̇ + ω̇ of an equatorial orbit; third bodies: the
//      quadrupole secular rates averaged over the body's orbit and the argument of perigee, i_b the
//      inclination of the body's orbit to the equator: the obliquity 23.44° for the Sun, 23.44° +
//      5.14° cos Ω_moon for the Moon, Ω_moon of Meeus 1998 eq. 47.7 in mid-2010); the LTV model has
//      neither (J2's normal acceleration at the centre is zero, its radial one constant).
//      ω = 2.71e-9 (J2) + 0.31e-9 (Sun) + 0.67e-9 (Moon) ≈ 3.7e-9 rad/s (6.7°/yr, the ≈ 53-year
//      inclination-vector cycle of GEO);
//  (c) the tesseral longitude gradient: λ̈ = J22 sectorial acceleration (sk/geo/slot.hpp, Soop's
//      closed form), at the centre only, so the satellite at ΔL lacks δλ̈ = (dλ̈/dλ) ΔL.
// A vector of size v rotated by ω t moves by v ω t at right angles; through eq. (2.43) at a random
// slot phase α that is, in RMS over α and over the uniform draws (RMS e = 8.8e-4/√3, RMS i and
// ΔL = 17.6e-4/√3):
//   R = a e ω t / √2,   N = a i ω t / √2,   T = √( (√2 a e ω t)² + (a |dλ̈/dλ| ΔL t²/2)² ).
// At t = 7 d: R 33 m, T 70 m, N 68 m (printed). Neglected: the anisotropic (ω-dependent) part of
// the third-body rates (< 1 % of the RMS), the Moon's distance and declination over the week, Δa's
// effect on the J2 rates and on J2's radial acceleration (≤ 4 m), the tidal in-plane gradients
// (phase shift of the half-daily terms by ΔL, ≈ 17 m at the largest ΔL).
// Band: the RMS of 60 Monte Carlo draws of a product of a uniform size and a uniform phase has a
// relative standard error of √(1.7/60)/2 = 8.4 % (kurtosis of U·cos φ), so 3 standard errors plus
// 5 % for the neglected terms: measured/model ∈ [0.70, 1.30].
// What the model explains (measured at h = 1,080 s, measured/model): N 73.3 m at 7 d (1.09) and
// 10.6 m at 1 d (1.10); R 40.1 m at 7 d (1.19). Asserted in the band. What it does not explain
// (open, docs/models.md "LTV model accuracy"): T 176.5 m at 7 d (2.48) and 27.5 m at 1 d (2.86), R
// 7.3 m at 1 d (1.52). Keeping one offset at a time (SK_LTV_MASK, below) puts the T excess in the
// ΔL element itself, growing linearly: 60 m at 7 d with no offset but Δn (a Δn error of 1.2e-11
// rad/s after 7 d at the centre), and a ΔL-rate error of ≈ 5e-9 rad/s per rad of ΔL offset and ≈
// 8e-9 rad/s per unit of e, which the slot-centre force gradients do not give (J22's radial
// gradient: 1.0e-10 per rad; the tides and J2: phase shifts or second order). For T and the 1-day R the model is asserted as a lower bound only (measured ≥ 0.70 ×
// model); the band is not widened to cover what is not understood.
// Diagnostic: SK_LTV_MASK=<letters> keeps only the listed initial offsets (a: Δn, e, i, L: ΔL);
// the assertions hold only for the full draw (unset).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/geo/ltv_model.hpp"
#include "sk/io/scenario.hpp"
#include "sk/orbit/states.hpp"
#include "sk/propagate/propagator.hpp"
#include "sk/sim/force_model.hpp"
#include "sk/geo/slot_centre_forces.hpp"
#include "sk/geo/slot_frame.hpp"
#include "sk/geo/slot.hpp"

namespace {

using namespace sk;

// Eq. (2.43) at the slot centre: element differences → radial, along-track, normal offsets (m).
Vec3d rtn_offset(const Vec6d& d, double alpha, double n, double a) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  return Vec3d(a * (-2.0 / (3.0 * n) * d(0) - c * d(1) - s * d(2)),
               a * (2.0 * s * d(1) - 2.0 * c * d(2) + d(5)), a * (s * d(3) - c * d(4)));
}

TEST(GeoLtvAccuracy, MonteCarloAgainstTruth) {
  const sim::Scenario scenario = io::default_scenario();
  const Epoch year_start = Epoch::from_calendar(2010, 1, 1);
  const sim::ForceModelEnvironment environment =
      sim::build_force_model(scenario.force_model, scenario.source, year_start - 86400.0, year_start + 375.0 * 86400.0);
  const auto rotation = environment.rotation;
  const geo::SlotFrame frame(rotation, scenario.slots.at(0).slot.longitude);
  const Dynamics dynamics = sim::make_dynamics(environment, scenario.satellites.at(0).spacecraft);
  const geo::SlotCentreForces forces = geo::slot_centre_forces(dynamics, frame);
  geo::SlotCentreEnvironment env;
  env.slot_right_ascension = forces.slot_right_ascension;
  env.perturbing_acceleration_rtn = [&forces](const Epoch& t) {
    return Vec3d(forces.geopotential_rtn(t) + forces.third_body_rtn(t) +
                 forces.illumination(t) * forces.srp_unshadowed_rtn(t));
  };
  env.n_geo = constants::earth_rotation_rate;
  env.a_geo = std::cbrt(constants::gm_earth / (constants::earth_rotation_rate * constants::earth_rotation_rate));

  propagate::IntegratorSettings truth;
  truth.kind = propagate::IntegratorKind::RK4;
  truth.rk4_step = 108.0;  // de Bruijn 2017 Table 4.2; < 1 m over 7 days

  const std::array<double, 4> steps = {540.0, 1080.0, 2160.0, 4320.0};
  constexpr int runs = 60;
  // sums of squared R, T, N errors per step size, at 1 and 7 days
  std::array<std::array<Vec3d, 2>, 4> sq;  // Eigen vectors are not zeroed by {}: zero them
  for (auto& per_step : sq)
    for (auto& v : per_step) v.setZero();
  Vec6d element_sq = Vec6d::Zero();
  std::mt19937_64 rng(20170503);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int run = 0; run < runs; ++run) {
    const double n = env.n_geo, a = env.a_geo;
    const double da = -500.0 + 1000.0 * u01(rng);
    const double e = 8.8e-4 * u01(rng), i = 17.6e-4 * u01(rng);
    const double raan = constants::two_pi * u01(rng), argp = constants::two_pi * u01(rng);
    Vec6d x0;
    x0 << -1.5 * n * da / a, e * std::cos(raan + argp), e * std::sin(raan + argp), i * std::cos(raan),
        i * std::sin(raan), -17.6e-4 + 35.2e-4 * u01(rng);
    {
      static const char* m = std::getenv("SK_LTV_MASK");  // diagnostic: keep only the listed elements
      if (m) {
        const std::string keep(m);
        if (keep.find('a') == std::string::npos) x0(0) = 0.0;
        if (keep.find('e') == std::string::npos) x0(1) = x0(2) = 0.0;
        if (keep.find('i') == std::string::npos) x0(3) = x0(4) = 0.0;
        if (keep.find('L') == std::string::npos) x0(5) = 0.0;
      }
    }
    const Epoch t0 = year_start + std::floor(358.0 * u01(rng)) * 86400.0 + 86400.0 * u01(rng);

    propagate::PropagationRequest req;
    req.start = t0;
    req.end = t0 + 7.0 * 86400.0;
    req.initial_state = frame.state_from_elements(t0, orbit::synchronous_from_vector(x0));
    req.output_step = 86400.0;
    const auto result = propagate::propagate(dynamics, truth, req);
    const Vec6d truth_1d = orbit::to_vector(frame.elements(result.samples[1].epoch, result.samples[1].state));
    const Vec6d truth_7d = orbit::to_vector(frame.elements(result.samples[7].epoch, result.samples[7].state));

    for (std::size_t s = 0; s < steps.size(); ++s) {
      const int per_day = static_cast<int>(std::lround(86400.0 / steps[s]));
      const geo::DiscreteLtvModel model(env, t0, steps[s], 7 * per_day);
      const auto x = model.propagate(x0);
      const Vec3d e1 = rtn_offset(x[static_cast<std::size_t>(per_day)] - truth_1d,
                                  env.slot_right_ascension(t0 + 86400.0), n, a);
      const Vec3d e7 = rtn_offset(x.back() - truth_7d, env.slot_right_ascension(t0 + 7.0 * 86400.0), n, a);
      if (s == 1) {
        const Vec6d d7 = x.back() - truth_7d;
        element_sq += d7.cwiseProduct(d7);
      }
      sq[s][0] += e1.cwiseProduct(e1);
      sq[s][1] += e7.cwiseProduct(e7);
    }
  }
  {
    const Vec6d r = (element_sq / runs).cwiseSqrt();
    std::printf("element error RMS at 7 d (h = 1080 s): dn %.3e ex %.3e ey %.3e ix %.3e iy %.3e dL %.3e\n", r(0), r(1),
                r(2), r(3), r(4), r(5));
  }
  std::array<std::array<Vec3d, 2>, 4> rms{};
  for (std::size_t s = 0; s < steps.size(); ++s) {
    for (int d = 0; d < 2; ++d) rms[s][static_cast<std::size_t>(d)] = (sq[s][static_cast<std::size_t>(d)] / runs).cwiseSqrt();
    std::printf("h = %5.0f s  RMS 1 d: R %7.1f T %8.1f N %7.1f m   7 d: R %7.1f T %8.1f N %7.1f m\n", steps[s],
                rms[s][0].x(), rms[s][0].y(), rms[s][0].z(), rms[s][1].x(), rms[s][1].y(), rms[s][1].z());
  }
  // The analytic error model of the header.
  const double n = env.n_geo, a = env.a_geo;
  constexpr double j2 = 1.0826e-3;  // −√5 C̄20 of EGM96/EGM2008 (4.84165e-4)
  const double r_ratio = constants::earth_radius / a;
  const double obliquity = 23.44 * constants::deg;
  // Meeus 1998 eq. 47.7: the Moon's ascending node at mid-2010 (T = 0.105 centuries from J2000).
  const double node_moon = (125.0445 - 1934.1363 * 0.105) * constants::deg;
  const double i_moon = obliquity + 5.14 * constants::deg * std::cos(node_moon);
  const double d_sun = constants::astronomical_unit, d_moon = 384400e3;
  auto third_body = [n](double gm, double d, double i) {
    return 0.75 * gm / (d * d * d) / n * (1.0 - 1.5 * std::sin(i) * std::sin(i));
  };
  const double omega_j2 = 1.5 * n * j2 * r_ratio * r_ratio;
  const double omega_sun = third_body(constants::gm_sun, d_sun, obliquity);
  const double omega_moon = third_body(constants::gm_moon, d_moon, i_moon);
  const double omega = omega_j2 + omega_sun + omega_moon;
  const double lon = scenario.slots.at(0).slot.longitude;
  const double dlon = 1e-3;
  const double gradient = std::abs(geo::j22_longitude_acceleration(lon + dlon) -
                                   geo::j22_longitude_acceleration(lon - dlon)) / (2.0 * dlon);
  const double rms_e = 8.8e-4 / std::sqrt(3.0), rms_i = 17.6e-4 / std::sqrt(3.0), rms_dl = 17.6e-4 / std::sqrt(3.0);
  auto model = [&](double t) {
    return Vec3d(a * rms_e * omega * t / std::sqrt(2.0),
                 std::hypot(std::sqrt(2.0) * a * rms_e * omega * t, a * gradient * rms_dl * t * t / 2.0),
                 a * rms_i * omega * t / std::sqrt(2.0));
  };
  const Vec3d model_1d = model(86400.0), model_7d = model(7.0 * 86400.0);
  std::printf("model: ω = %.3e (J2) + %.3e (Sun) + %.3e (Moon, i_b %.2f°) = %.3e rad/s; |dλ̈/dλ| %.3e /s²\n",
              omega_j2, omega_sun, omega_moon, i_moon / constants::deg, omega, gradient);
  std::printf("model RMS 1 d: R %7.1f T %8.1f N %7.1f m   7 d: R %7.1f T %8.1f N %7.1f m\n", model_1d.x(),
              model_1d.y(), model_1d.z(), model_7d.x(), model_7d.y(), model_7d.z());
  std::printf("measured/model at h = 1080 s: 1 d %.3f %.3f %.3f  7 d %.3f %.3f %.3f\n", rms[1][0].x() / model_1d.x(),
              rms[1][0].y() / model_1d.y(), rms[1][0].z() / model_1d.z(), rms[1][1].x() / model_7d.x(),
              rms[1][1].y() / model_7d.y(), rms[1][1].z() / model_7d.z());
  for (int c = 0; c < 3; ++c) {
    // 1. No gain below ~3,000 s: halving 1,080 s to 540 s changes the 7-day RMS by < 5 %. (The RK4
    //    quadrature error of the half-daily forcing at h = 1,080 s is (2 n h)⁴/2880 = 2e-7 of its
    //    response, so the model error, not the step, sets the RMS.)
    EXPECT_NEAR(rms[0][1](c) / rms[1][1](c), 1.0, 0.05) << "component " << c;
    // 2. and 4. The RMS at h = 1,080 s is the analytic model's within the band of the header where
    //    the model explains it (N at 1 and 7 days, R at 7 days; so the growth is the model's, linear,
    //    7×); elsewhere the model is a lower bound (open excess, header).
    const bool explained_7d = c != 1, explained_1d = c == 2;
    if (explained_7d)
      EXPECT_NEAR(rms[1][1](c) / model_7d(c), 1.0, 0.30) << "component " << c;
    else
      EXPECT_GE(rms[1][1](c) / model_7d(c), 0.70) << "component " << c;
    if (explained_1d)
      EXPECT_NEAR(rms[1][0](c) / model_1d(c), 1.0, 0.30) << "component " << c;
    else
      EXPECT_GE(rms[1][0](c) / model_1d(c), 0.70) << "component " << c;
    // The thesis's "roughly linear" growth where the model does not give it: 7-day / 1-day RMS
    // within 7 ± a factor 2 (the thesis gives no figures; measured T 6.4, R 5.5).
    if (!explained_1d) {
      const double growth = rms[1][1](c) / rms[1][0](c);
      EXPECT_GT(growth, 3.5) << "component " << c;
      EXPECT_LT(growth, 14.0) << "component " << c;
    }
  }
  // 3. Below the OD-only prediction uncertainty after one week (400 / 4,000 / 1,800 m): the
  //    thesis's claim, with the margin it has.
  EXPECT_LT(rms[1][1].x(), 400.0);
  EXPECT_LT(rms[1][1].y(), 4000.0);
  EXPECT_LT(rms[1][1].z(), 1800.0);
}

}  // namespace
