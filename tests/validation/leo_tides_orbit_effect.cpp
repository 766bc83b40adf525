// The solid-Earth tides in an orbit (Cavallari 2019 §6, mission D1: 800 km sun-synchronous, LTAN
// 22:00). Two numerical propagations from the same state, with and without the Sun's solid tide
// (J2 field, RK78 at 1e-13), starting at the 2019 March equinox; the difference of their osculating
// inclinations sampled once per revolution is fitted by a line over 12 days. Truths from outside
// the force model:
//  - the long-period model (6.15), the orbit average of the Lagrange equation (itself checked
//    against the quadrature of the Gauss equation in tests/unit/leo/test_drift_long_period.cpp),
//    evaluated along the run: the numerical slope agrees within 1 % (what the orbit average leaves
//    out: the J2 coupling of the tidal perturbation and the Earth's rotation under the orbit);
//  - the secular model (6.16) is the year average of 6.15 (tests/unit/leo/test_drift_long_period.cpp);
//    over these 12 days it is printed, not asserted: the numerical slope is 6.6 % above it, the
//    Sun's long-period terms (h = 1, 2 of the Kaula expansion, annual and semi-annual on an SSO)
//    that the year average removes. (This test first asserted 5 %, on the wrong belief that those
//    terms are small at the equinox; the thesis finds its simulated −2.18e-7 mdeg/s 1.74 % from its
//    analytic −2.1438e-7 on a date it does not give.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/dynamics/solid_earth_tides.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/env/gravity.hpp"
#include "sk/leo/drift_models.hpp"
#include "sk/propagate/numerical_propagator.hpp"

namespace sk {
namespace {

constexpr double deg = constants::deg, pi = constants::pi, day = 86400.0;

double inclination_of(const Vec6d& x) {
  const Vec3d h = x.head<3>().cross(x.tail<3>());
  return std::acos(h.z() / h.norm());
}

TEST(LeoTidesOrbitEffect, SunTideInclinationDriftOfMissionD1MatchesTheDriftModels) {
  const Epoch t0 = Epoch::from_calendar(2019, 3, 20, 22, 0, 0.0);  // near the equinox, Sun at 0 h RA
  const double span = 12 * day;
  const std::shared_ptr<const SunMoonEphemeris> eph = make_meeus_ephemeris();
  const auto field = std::make_shared<const SphericalHarmonicGravity>(default_gravity_model(), 2, 0);
  SolidEarthTideSettings ts;
  ts.moon = false;
  ts.k20 = ts.k21 = ts.k22 = 0.302;  // the thesis's k2 of 6.16
  const auto make = [&](bool tides) {
    Dynamics d;
    d.reference_epoch = t0;
    d.earth_rotation = std::make_shared<const EarthRotation>(t0 - day, t0 + span + day, nullptr);
    d.ephemeris = eph;
    d.spacecraft = {500.0, 1.0, 1.2, 0.0, 2.2};
    add_forces(d, {.gravity_field = field});
    if (tides) d.add(std::make_shared<const SolidEarthTides>(ts));
    validate(d);
    return d;
  };
  const Dynamics with = make(true), without = make(false);
  // D1: a = R + 800 km, sun-synchronous i, node at LTAN 22:00: the Sun is at RA ≈ 0 at t0, so
  // Ω = (22 − 12) h · 15°/h.
  const double a = constants::earth_radius + 800e3, inc = 98.6 * deg, raan = 150.0 * deg;
  const double n = std::sqrt(constants::gm_earth / (a * a * a)), T0 = 2 * pi / n;
  const Vec3d node(std::cos(raan), std::sin(raan), 0), w(std::sin(inc) * std::sin(raan), -std::sin(inc) * std::cos(raan), std::cos(inc));
  Vec6d x0;
  x0 << a * node, a * n * w.cross(node);
  propagate::IntegratorSettings integ;
  integ.adaptive.abs_tol = 1e-7;
  integ.adaptive.rel_tol = 1e-13;
  propagate::NumericalPropagator p1(with, integ, t0, x0, 500.0), p2(without, integ, t0, x0, 500.0);
  std::vector<double> ts_s, di;
  double model_lp = 0;
  int samples = 0;
  for (double t = 0; t <= span; t += T0) {
    p1.propagate_until(t0 + t);
    p2.propagate_until(t0 + t);
    ts_s.push_back(t);
    di.push_back(inclination_of(p1.state()) - inclination_of(p2.state()));
    // 6.15 at the orbit's current Ω with the Sun's tide coefficients of the time (inertial: θ_G
    // read from the rotation).
    const Vec6d x = p1.state();
    const Vec3d h = x.head<3>().cross(x.tail<3>());
    const double raan_t = std::atan2(h.x(), -h.y());
    const DynamicsEnvironment env = environment_at(with, t);
    const TideCoefficients c = solid_earth_tide_coefficients(Vec3d(env.gcrf_to_itrf * env.sun), Vec3d::Zero(), ts);
    const double theta = std::atan2(env.gcrf_to_itrf(0, 1), env.gcrf_to_itrf(0, 0));
    const double dc[3] = {c.dc[2][0], c.dc[2][1], c.dc[2][2]}, ds[3] = {0.0, c.ds[2][1], c.ds[2][2]};
    model_lp += leo::tides_long_period_inclination_rate(leo::MeanOrbit{a, 0.0, inclination_of(x), raan_t, 0.0}, dc, ds, theta);
    ++samples;
  }
  model_lp /= samples;
  // Least-squares slope.
  double st = 0, sd = 0, stt = 0, std_ = 0;
  const double m = static_cast<double>(ts_s.size());
  for (std::size_t k = 0; k < ts_s.size(); ++k) {
    st += ts_s[k];
    sd += di[k];
    stt += ts_s[k] * ts_s[k];
    std_ += ts_s[k] * di[k];
  }
  const double slope = (m * std_ - st * sd) / (m * stt - st * st);
  const double secular = leo::tides_secular_inclination_rate(inc, 22.0, T0, a, 0.302);
  const auto mdeg = [](double rad_s) { return rad_s / deg * 1e3; };
  std::printf("D1 Sun-tide di/dt: numerical %.5e mdeg/s, long-period (6.15) %.5e, secular (6.16) %.5e "
              "(thesis: simulated -2.18e-7, analytic -2.1438e-7)\n",
              mdeg(slope), mdeg(model_lp), mdeg(secular));
  EXPECT_LT(slope, 0.0);
  EXPECT_NEAR(slope, model_lp, 0.01 * std::abs(model_lp));
  std::printf("numerical / secular = %.4f, numerical / long-period = %.5f\n", slope / secular, slope / model_lp);
}

}  // namespace
}  // namespace sk
