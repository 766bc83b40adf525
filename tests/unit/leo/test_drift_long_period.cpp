// The drift models of Cavallari 2019 ch. 6 beyond the Sun's secular term (sk/leo/drift_models.hpp):
// tides secular (6.16) and long period (6.15), the Moon's six terms (6.25–6.30), Lamy-Azema (2.29)
// and King-Hele's C (6.23). Truth: an independent quadrature of the Gauss equations
//   di/dt = r cos u a_N/h,  da/dt = (2a²/h)(e sin ν a_R + (p/r) a_T)
// over one revolution (uniform in mean anomaly), with the acceleration of the force itself: the
// ΔC̄/ΔS̄ field of sk/dynamics/solid_earth_tides (the Earth and the bodies frozen over the orbit: the
// orbit average these long-period models are), the exact third-body acceleration, drag in a
// rotating exponential atmosphere. Each test states its tolerance and why.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <utility>

#include "sk/core/error.hpp"

#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"
#include "sk/dynamics/solid_earth_tides.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/leo/drift_models.hpp"

namespace {

using namespace sk;
using namespace sk::leo;
constexpr double deg = constants::deg, pi = constants::pi, mu = constants::gm_earth;

struct Rates {
  double di = 0, da = 0;
};

// Orbit average of the Gauss di/dt and da/dt under acceleration f(r, v) (inertial).
Rates gauss_average(const MeanOrbit& o, const std::function<Vec3d(const Vec3d&, const Vec3d&)>& f, int n_points = 720) {
  const double cO = std::cos(o.raan), sO = std::sin(o.raan), ci = std::cos(o.inclination), si = std::sin(o.inclination);
  const Vec3d node(cO, sO, 0.0), w(si * sO, -si * cO, ci), m = w.cross(node);
  const double p = o.a * (1 - o.e * o.e), h = std::sqrt(mu * p);
  Rates out;
  for (int k = 0; k < n_points; ++k) {
    const double M = 2 * pi * k / n_points;
    double E = M;
    for (int it = 0; it < 30; ++it) E -= (E - o.e * std::sin(E) - M) / (1 - o.e * std::cos(E));
    const double nu = 2 * std::atan2(std::sqrt(1 + o.e) * std::sin(E / 2), std::sqrt(1 - o.e) * std::cos(E / 2));
    const double r = p / (1 + o.e * std::cos(nu)), u = o.arg_perigee + nu;
    const Vec3d rhat = std::cos(u) * node + std::sin(u) * m, that = w.cross(rhat);
    const Vec3d rv = r * rhat, vv = (mu / h) * (o.e * std::sin(nu) * rhat + (1 + o.e * std::cos(nu)) * that);
    const Vec3d acc = f(rv, vv);
    out.di += r * std::cos(u) * acc.dot(w) / h;
    out.da += 2 * o.a * o.a / h * (o.e * std::sin(nu) * acc.dot(rhat) + p / r * acc.dot(that));
  }
  out.di /= n_points;
  out.da /= n_points;
  return out;
}

Mat3d rot_z(double t) {
  Mat3d R;
  R << std::cos(t), std::sin(t), 0, -std::sin(t), std::cos(t), 0, 0, 0, 1;
  return R;  // inertial → rotated by t (x_rot = R x)
}

const Epoch kT0 = Epoch::from_calendar(2019, 3, 1, 0, 0, 0.0);

// 6.15 against the quadrature for missions D1 (800 km, 22:00) and B2 (689 km, 06:00), Sun and
// Moon tides at a month of epochs. For e = 0 the orbit average of the degree-2 field is exactly
// the l = 2, p = 1 terms and degree 3 averages out on the uniform grid: agreement to rounding
// (1e-9 of the largest rate; the rates cross zero). The thesis reaches 0.0093 % (D1) and 0.13 %
// (B2) against a numerical trend, which includes what the orbit average leaves out.
TEST(TidesLongPeriodDrift, EqualsTheOrbitAverageOfTheGaussEquation) {
  auto eph = make_meeus_ephemeris();
  const SolidEarthTideSettings s;
  for (const double a : {constants::earth_radius + 800e3, constants::earth_radius + 689e3}) {
    double largest = 0, worst = 0;
    for (int day = 0; day < 30; day += 2) {
      const Epoch t = kT0 + day * 86400.0 + 5000.0 * day;
      const double theta = 0.3 + 1.7 * day;  // any Earth angle: the check is of the averaging
      const Mat3d R = rot_z(theta);
      const TideCoefficients c = solid_earth_tide_coefficients(Vec3d(R * eph->sun(t)), Vec3d(R * eph->moon(t)), s);
      const MeanOrbit o{a, 0.0, 98.6 * deg, 0.4 * day + 1.0, 0.0};
      const double dc[3] = {c.dc[2][0], c.dc[2][1], c.dc[2][2]}, ds[3] = {0.0, c.ds[2][1], c.ds[2][2]};
      const double model = tides_long_period_inclination_rate(o, dc, ds, theta);
      const Rates q = gauss_average(o, [&](const Vec3d& r, const Vec3d&) {
        return Vec3d(R.transpose() * tide_field_acceleration(c, Vec3d(R * r), s));
      });
      largest = std::max(largest, std::abs(q.di));
      worst = std::max(worst, std::abs(model - q.di));
      EXPECT_LT(std::abs(q.da), 1e-12) << "a conservative force: no mean da/dt";
    }
    EXPECT_GT(largest, 1e-14);  // ≈ 1e-13 rad/s
    EXPECT_LT(worst, 1e-9 * largest) << "a " << a;
  }
}

// 6.16 is the year average of 6.15 for the Sun's tide on a sun-synchronous orbit (Ω − λ_⊙ fixed,
// circular Sun, one k2): the second method is 6.15 (itself checked above) averaged over λ_⊙ on a
// uniform grid, exact for this trigonometric polynomial: 1e-9 relative. For D1 (a = R + 800 km,
// LTAN 22:00, T0 = 6052 s) the thesis's analytic value is −2.1438e-7 mdeg/s (its simulated
// −2.18e-7); ours with R = 6378.1363 km and i = 98.6°: printed, and checked to 2 % of −2.1438e-7
// (the thesis's a, i and R_e are not given).
TEST(TidesSecularDrift, IsTheYearAverageOfTheLongPeriodModel) {
  const SunSecularSettings ss;
  SolidEarthTideSettings s;
  s.moon = false;
  s.k20 = s.k21 = s.k22 = 0.302;
  const double a = constants::earth_radius + 800e3, inc = 98.6 * deg, T0 = 2 * pi * std::sqrt(a * a * a / mu);
  for (double H : {22.0, 10.5, 3.0}) {
    double avg = 0;
    const int nl = 360;
    for (int k = 0; k < nl; ++k) {
      const double lambda = 2 * pi * k / nl, eps = ss.obliquity;
      const double au = constants::astronomical_unit;
      const Vec3d sun = au * Vec3d(std::cos(lambda), std::sin(lambda) * std::cos(eps), std::sin(lambda) * std::sin(eps));
      const double raan = lambda + (H - 12.0) * pi / 12.0;
      // Circular Sun of period T_SO: GM_⊙ = n_⊙² AU³ so that the tide's size is the model's.
      SolidEarthTideSettings sk = s;
      const double ns = 2 * pi / ss.year;
      sk.gm_sun = ns * ns * au * au * au;
      const TideCoefficients c = solid_earth_tide_coefficients(sun, Vec3d::Zero(), sk);
      const double dc[3] = {c.dc[2][0], c.dc[2][1], c.dc[2][2]}, ds[3] = {0.0, c.ds[2][1], c.ds[2][2]};
      avg += tides_long_period_inclination_rate(MeanOrbit{a, 0.0, inc, raan, 0.0}, dc, ds, 0.0);
    }
    avg /= nl;
    const double secular = tides_secular_inclination_rate(inc, H, T0, a, 0.302);
    EXPECT_NEAR(secular, avg, 1e-9 * std::abs(avg)) << "H " << H;
    if (H == 22.0) {
      const double mdeg_per_s = secular / deg * 1e3;
      std::printf("D1 tides secular di/dt = %.5e mdeg/s (thesis analytic -2.1438e-7, simulated -2.18e-7)\n", mdeg_per_s);
      EXPECT_NEAR(mdeg_per_s, -2.1438e-7, 0.02 * 2.1438e-7);
    }
  }
  // Zero at dawn/dusk like the Sun's term it scales.
  EXPECT_LT(std::abs(tides_secular_inclination_rate(inc, 6.0, T0, a)), 1e-14 * std::abs(tides_secular_inclination_rate(inc, 3.0, T0, a)));
}

// The Moon's six terms against the quadrature with the exact third-body acceleration: the terms
// are l = 2; l = 3 averages out on a circular orbit and l = 4 is (a/r_M)² ≈ 3.5e-4 of l = 2, so the
// tolerance is 1e-3 of the largest quadrature value over the epochs (the sum crosses zero).
TEST(MoonLongPeriodDrift, SixTermsEqualTheOrbitAverageOfTheThirdBody) {
  auto eph = make_meeus_ephemeris();
  for (const double inc : {98.6 * deg, 88.0 * deg, 66.0 * deg}) {
    double largest = 0, worst = 0;
    for (int day = 0; day < 28; ++day) {
      const Epoch t = kT0 + day * 86400.0;
      const Vec3d rm = eph->moon(t), vm = (eph->moon(t + 60.0) - eph->moon(t - 60.0)) / 120.0;
      const MeanOrbit o{constants::earth_radius + 1200e3, 0.0, inc, 0.7 + 0.05 * day, 0.0};
      const MoonTerms terms = moon_long_period_inclination_rate(o, moon_direction(rm, vm));
      const Rates q = gauss_average(o, [&](const Vec3d& r, const Vec3d&) {
        const Vec3d d = rm - r;
        return Vec3d(constants::gm_moon * (d / std::pow(d.norm(), 3) - rm / std::pow(rm.norm(), 3)));
      });
      largest = std::max(largest, std::abs(q.di));
      worst = std::max(worst, std::abs(terms.total() - q.di));
      // Lamy-Azema is the same l = 2 average in another form.
      EXPECT_NEAR(lamy_azema_inclination_rate(o, rm, constants::gm_moon), terms.total(), 1e-9 * largest + 1e-22);
    }
    EXPECT_GT(largest, 1e-13);
    EXPECT_LT(worst, 1e-3 * largest) << "i " << inc / deg;
  }
}

// Lamy-Azema on an eccentric orbit against the quadrature of the l = 2 tidal acceleration
// (μ₃/d³)(3(ŝ·r)ŝ − r), whose average it is exactly: 1e-9 relative, for the Sun and the Moon, with
// (1 − e²) for the printed "(e²)" (Appendix A); the literal reading fails by far more.
TEST(LamyAzemaDrift, IsTheOrbitAverageOfTheQuadrupoleThirdBodyTide) {
  auto eph = make_meeus_ephemeris();
  for (const double e : {0.0, 0.01, 0.1}) {
    for (int k = 0; k < 6; ++k) {
      const Epoch t = kT0 + k * 5.3 * 86400.0;
      const MeanOrbit o{7.2e6, e, (50.0 + 9 * k) * deg, 0.3 + k, 0.2 + 0.9 * k};
      for (const auto& [body, gmb] : {std::pair{eph->sun(t), constants::gm_sun}, std::pair{eph->moon(t), constants::gm_moon}}) {
        const Vec3d s = body.normalized();
        const double k3 = gmb / std::pow(body.norm(), 3);
        const Rates q = gauss_average(o, [&](const Vec3d& r, const Vec3d&) { return Vec3d(k3 * (3 * r.dot(s) * s - r)); }, 2000);
        EXPECT_NEAR(lamy_azema_inclination_rate(o, body, gmb), q.di, 1e-9 * std::abs(q.di) + 1e-24) << "e " << e;
      }
    }
  }
}

// King-Hele's C against the ratio of the quadratures of di/dt and da/dt under drag in a spherical
// exponential atmosphere rotating with the Earth. King-Hele expands in e and replaces the rotation
// factor by its value at perigee (√Q); the terms left out are O(e) and O(r ω_⊕ /v)² ≈ 4e-3 of C:
// tolerance 1 %.
TEST(KingHeleDrift, RatioOfInclinationToSmaDecayMatchesTheQuadrature) {
  for (const double e : {1e-4, 1e-3, 5e-3}) {
    for (const double inc : {98.0 * deg, 66.0 * deg, 20.0 * deg}) {
      const MeanOrbit o{constants::earth_radius + 600e3, e, inc, 0.5, 40 * deg};
      const KingHeleSettings ks;
      const double rp = o.a * (1 - e), H = ks.scale_height;
      const Vec3d omega(0, 0, ks.earth_rate);
      const Rates q = gauss_average(o, [&](const Vec3d& r, const Vec3d& v) {
        const double rho = 1e-12 * std::exp(-(r.norm() - rp) / H);
        const Vec3d vr = v - omega.cross(r);
        return Vec3d(-0.5 * rho * 0.01 * vr.norm() * vr);
      }, 4000);
      const double c_quad = q.di / q.da, c_kh = king_hele_inclination_to_sma_ratio(o, ks);
      EXPECT_LT(q.da, 0.0);
      EXPECT_NEAR(c_kh, c_quad, 0.01 * std::abs(c_quad)) << "e " << e << " i " << inc / deg;
      EXPECT_DOUBLE_EQ(king_hele_inclination_rate(c_kh, -2e-5), -2e-5 * c_kh);
    }
  }
}

TEST(DriftModels, RefuseOrbitsOutsideTheirDomain) {
  const double dc[3] = {0, 0, 0}, ds[3] = {0, 0, 0};
  EXPECT_THROW((void)tides_long_period_inclination_rate(MeanOrbit{7e6, 0.0, 0.0, 0.0, 0.0}, dc, ds, 0.0), InputError);
  EXPECT_THROW((void)king_hele_inclination_to_sma_ratio(MeanOrbit{7e6, 0.3, 1.0, 0.0, 0.0}), InputError);
  EXPECT_THROW((void)lamy_azema_inclination_rate(MeanOrbit{std::nan(""), 0.0, 1.0, 0.0, 0.0}, Vec3d(1, 0, 0), 1.0), InputError);
  EXPECT_THROW((void)tides_secular_inclination_rate(1.7, 10.5, 6000.0, 6e6), InputError);
}

}  // namespace
