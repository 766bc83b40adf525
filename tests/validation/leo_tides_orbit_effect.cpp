// The solid-Earth tides in an orbit (Cavallari 2019 §6, missions D1: 800 km sun-synchronous, LTAN
// 22:00, and B2: 689 km, LTAN 06:00). Two numerical propagations from the same state, with and
// without the Sun's solid tide (J2 field, RK78 at 1e-13), from the 2019 March equinox (D1) and the
// June solstice (B2); the difference of their osculating
// inclinations sampled once per revolution is fitted by a line over 12 days. Truths from outside
// the force model:
//  - the long-period model (6.15), the orbit average of the Lagrange equation (itself checked
//    against the quadrature of the Gauss equation in tests/unit/leo/test_drift_long_period.cpp),
//    integrated along the run and fitted like the numerical curve: the slopes agree within 1 % (what the orbit average leaves
//    out: the J2 coupling of the tidal perturbation and the Earth's rotation under the orbit);
//  - the secular model (6.16) is the year average of 6.15 (tests/unit/leo/test_drift_long_period.cpp);
//    over these 12 days it is printed, not asserted: D1's numerical slope is 7.2 % above it, the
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

struct Drift {
  double numerical, long_period, secular;  // rad/s
};

// Mission at altitude alt, SSO inclination inc, node at local time ltan_h at t0.
Drift tide_drift(const Epoch& t0, double alt, double inc, double ltan_h, bool with_moon) {
  const double span = 12 * day;
  const std::shared_ptr<const SunMoonEphemeris> eph = make_meeus_ephemeris();
  const auto field = std::make_shared<const SphericalHarmonicGravity>(default_gravity_model(), 2, 0);
  SolidEarthTideSettings ts;
  ts.moon = with_moon;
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
  // The node at local time H: Ω = RA_⊙ + (H − 12 h) 15°/h.
  const Vec3d sun0 = eph->sun(t0);
  const double a = constants::earth_radius + alt, raan = std::atan2(sun0.y(), sun0.x()) + (ltan_h - 12.0) * pi / 12.0;
  const double n = std::sqrt(constants::gm_earth / (a * a * a)), T0 = 2 * pi / n;
  const Vec3d node(std::cos(raan), std::sin(raan), 0), w(std::sin(inc) * std::sin(raan), -std::sin(inc) * std::cos(raan), std::cos(inc));
  Vec6d x0;
  x0 << a * node, a * n * w.cross(node);
  propagate::IntegratorSettings integ;
  integ.adaptive.abs_tol = 1e-7;
  integ.adaptive.rel_tol = 1e-13;
  propagate::NumericalPropagator p1(with, integ, t0, x0, 500.0), p2(without, integ, t0, x0, 500.0);
  std::vector<double> ts_s, di, model_di;  // numerical Δi, and 6.15 integrated along the run
  double model_rate_prev = 0;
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
    const TideCoefficients c = solid_earth_tide_coefficients(Vec3d(env.gcrf_to_itrf * env.sun), Vec3d(env.gcrf_to_itrf * env.moon), ts);
    const double theta = std::atan2(env.gcrf_to_itrf(0, 1), env.gcrf_to_itrf(0, 0));
    const double dc[3] = {c.dc[2][0], c.dc[2][1], c.dc[2][2]}, ds[3] = {0.0, c.ds[2][1], c.ds[2][2]};
    const double rate = leo::tides_long_period_inclination_rate(leo::MeanOrbit{a, 0.0, inclination_of(x), raan_t, 0.0}, dc, ds, theta);
    model_di.push_back(model_di.empty() ? 0.0 : model_di.back() + 0.5 * (rate + model_rate_prev) * T0);
    model_rate_prev = rate;
  }
  // Least-squares slopes of both curves, fitted alike (the lunar terms are periodic over the span:
  // the slope of a fit is not the mean rate, so the model is integrated and fitted the same way).
  const auto slope_of = [&](const std::vector<double>& y) {
    double st = 0, sy = 0, stt = 0, sty = 0;
    const double m = static_cast<double>(ts_s.size());
    for (std::size_t k = 0; k < ts_s.size(); ++k) {
      st += ts_s[k];
      sy += y[k];
      stt += ts_s[k] * ts_s[k];
      sty += ts_s[k] * y[k];
    }
    return (m * sty - st * sy) / (m * stt - st * st);
  };
  const double slope = slope_of(di), model_lp = slope_of(model_di);
  return {slope, model_lp, leo::tides_secular_inclination_rate(inc, ltan_h, T0, a, 0.302)};
}

const auto mdeg = [](double rad_s) { return rad_s / deg * 1e3; };

// D1: 800 km, i = 98.60° (sun-synchronous), LTAN 22:00, from the 2019 March equinox.
TEST(LeoTidesOrbitEffect, SunTideInclinationDriftOfMissionD1MatchesTheLongPeriodModel) {
  const Drift d = tide_drift(Epoch::from_calendar(2019, 3, 20, 22, 0, 0.0), 800e3, 98.60 * deg, 22.0, false);
  std::printf("D1 Sun-tide di/dt: numerical %.5e mdeg/s, long-period (6.15) %.5e, secular (6.16) %.5e "
              "(thesis: simulated -2.18e-7, analytic -2.1438e-7); numerical/long-period %.5f, numerical/secular %.4f\n",
              mdeg(d.numerical), mdeg(d.long_period), mdeg(d.secular), d.numerical / d.long_period, d.numerical / d.secular);
  EXPECT_LT(d.numerical, 0.0);
  EXPECT_NEAR(d.numerical, d.long_period, 0.01 * std::abs(d.long_period));
}

// B2: 689 km, i = 98.13°, LTAN 06:00 (dawn: the Sun's secular term vanishes and its long-period
// terms are ≈ 1 % of D1's, 3e-9 mdeg/s at the solstice, too small for a 1 % check on 12 days: a
// first version with the Sun alone found 23 %, an absolute difference of the size of D1's 0.15 %).
// With the Moon's tide too, as the thesis's truth (both bodies in 6.15's ΔC_lm); the lunar terms
// are periodic over the span, hence the model integrated and fitted like the numerical curve.
TEST(LeoTidesOrbitEffect, SunAndMoonTideInclinationDriftOfMissionB2MatchesTheLongPeriodModel) {
  const Drift d = tide_drift(Epoch::from_calendar(2019, 6, 21, 16, 0, 0.0), 689e3, 98.13 * deg, 6.0, true);
  std::printf("B2 Sun+Moon-tide di/dt: numerical %.5e mdeg/s, long-period (6.15) %.5e; numerical/long-period %.5f\n",
              mdeg(d.numerical), mdeg(d.long_period), d.numerical / d.long_period);
  EXPECT_GT(std::abs(d.long_period), 1e-14);
  EXPECT_NEAR(d.numerical, d.long_period, 0.01 * std::abs(d.long_period));
}

}  // namespace
}  // namespace sk
