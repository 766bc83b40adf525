// Solid-Earth tides, IERS 2010 step 1 (sk/dynamics/solid_earth_tides.hpp). Truths from outside the
// code under test:
//  - a second method: with one Love number per degree the ΔC̄/ΔS̄ field of eq. 6.6 is, by the
//    addition theorem of the Legendre functions, the potential of the body's tide raised on the
//    Earth, ΔV_n = k_n GM_j R^(2n+1) P_n(cos ψ)/(r_j^(n+1) r^(n+1)) (IERS 2010 eq. 6.5, ψ the angle
//    between satellite and body), whose gradient is written here by hand; the two agree to rounding
//    (1e-12 relative);
//  - the magnitudes: |ΔC̄_20| of the order of 1e-9 to 1e-8 (the Moon alone at its mean distance on
//    the equator gives k20/5 (M_M/M_⊕)(R/r_M)³ P̄_20(0) = −3.8e-9), and an acceleration of order
//    1e-7 m/s² in LEO (Montenbruck & Gill 2000 Fig. 3.1);
//  - the gradient against central differences of the acceleration, and the DA expansion against
//    the double model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/dynamics/solid_earth_tides.hpp"
#include "sk/env/ephemeris.hpp"

namespace {

using namespace sk;

const Epoch kT0 = Epoch::from_calendar(2019, 3, 1, 3, 0, 0.0);

// ∇ of k GM_j R^(2n+1)/r_j^(n+1) · P_n(u)/r^(n+1), u = r̂·ŝ, for n = 2, 3.
Vec3d closed_form_tide(const Vec3d& r, const Vec3d& body, double gm_body, double k, int n) {
  const double R = constants::earth_radius, rn = r.norm(), rb = body.norm();
  const Vec3d s = body / rb;
  const double u = r.dot(s) / rn;
  const double p = n == 2 ? 0.5 * (3 * u * u - 1) : 0.5 * (5 * u * u * u - 3 * u);
  const double dp = n == 2 ? 3 * u : 0.5 * (15 * u * u - 3);
  const Vec3d grad_u = s / rn - u * r / (rn * rn);
  const Vec3d grad_f = dp * grad_u / std::pow(rn, n + 1) - (n + 1) * p * r / std::pow(rn, n + 3);
  return k * gm_body * std::pow(R, 2 * n + 1) / std::pow(rb, n + 1) * grad_f;
}

TEST(SolidEarthTides, Equation66EqualsTheTidalPotentialOfThePointMasses) {
  auto eph = make_meeus_ephemeris();
  SolidEarthTideSettings s;
  s.k20 = s.k21 = s.k22 = 0.30;
  s.k30 = s.k31 = s.k32 = s.k33 = 0.093;
  for (int day = 0; day < 30; day += 3) {
    const Epoch t = kT0 + day * 86400.0 + 3600.0 * day;
    // The body positions in any Earth-fixed frame: the check is frame-free (use GCRF as "ITRF").
    const Vec3d sun = eph->sun(t), moon = eph->moon(t);
    const TideCoefficients c = solid_earth_tide_coefficients(sun, moon, s);
    for (const Vec3d& r : {Vec3d(6878e3, 0, 0), Vec3d(1000e3, -5000e3, 4700e3), Vec3d(-300e3, 200e3, -7100e3),
                           Vec3d(26000e3, 3000e3, 1000e3)}) {
      const Vec3d a1 = tide_field_acceleration(c, r, s);
      Vec3d a2 = Vec3d::Zero();
      for (int n = 2; n <= 3; ++n) {
        const double k = n == 2 ? 0.30 : 0.093;
        a2 += closed_form_tide(r, sun, constants::gm_sun, k, n) + closed_form_tide(r, moon, constants::gm_moon, k, n);
      }
      EXPECT_LT((a1 - a2).norm(), 1e-12 * a2.norm()) << "day " << day << " |a| " << a2.norm();
      if (r.norm() < 7.2e6) {  // LEO: of order 1e-7 m/s² (M&G 2000 Fig. 3.1)
        EXPECT_GT(a2.norm(), 1e-8);
        EXPECT_LT(a2.norm(), 1e-6);
      }
    }
  }
}

TEST(SolidEarthTides, DegreeTwoZonalCorrectionIsOfOrderOneInOneHundredMillion) {
  auto eph = make_meeus_ephemeris();
  const SolidEarthTideSettings s;
  // The Moon alone on the equator at 384400 km: k20/5 (M_M/M_⊕)(R/r)³ P̄_20(0).
  SolidEarthTideSettings moon_only = s;
  moon_only.sun = false;
  const TideCoefficients eq = solid_earth_tide_coefficients(Vec3d::Zero(), Vec3d(384400e3, 0, 0), moon_only);
  const double expected = 0.299 / 5 * (constants::gm_moon / constants::gm_earth) * std::pow(constants::earth_radius / 384400e3, 3) *
                          (-std::sqrt(5.0) / 2);
  EXPECT_NEAR(eq.dc[2][0], expected, 1e-15);
  EXPECT_NEAR(eq.dc[2][0], -3.76e-9, 0.01e-9);
  double lo = 1, hi = -1;
  for (int h = 0; h < 24 * 30; h += 3) {
    const Epoch t = kT0 + h * 3600.0;
    const TideCoefficients c = solid_earth_tide_coefficients(eph->sun(t), eph->moon(t), s);
    lo = std::min(lo, c.dc[2][0]);
    hi = std::max(hi, c.dc[2][0]);
    for (int n = 2; n <= 3; ++n)
      for (int m = 0; m <= n; ++m) {
        EXPECT_LT(std::abs(c.dc[n][m]), 3e-8);
        EXPECT_LT(std::abs(c.ds[n][m]), 3e-8);
      }
  }
  // Sun and Moon both near the equator (2019 March): ≈ −5e-9. Over a month the Moon's declination
  // swings to at least 18.3° (minor standstill), which moves P̄_20 by √5/2 · 3 sin²18.3° = 0.33 and
  // the Moon's ΔC̄_20 by ≥ 1.1e-9.
  std::printf("Delta C20 bar over March 2019: %.3e to %.3e\n", lo, hi);
  EXPECT_LT(lo, -4e-9);
  EXPECT_GT(hi - lo, 1.0e-9);
  EXPECT_LT(hi, 1e-8);
}

TEST(SolidEarthTides, GradientAndDaExpansionAgreeWithTheAcceleration) {
  Dynamics d;
  d.reference_epoch = kT0;
  d.earth_rotation = std::make_shared<const EarthRotation>(kT0 - 86400.0, kT0 + 86400.0, nullptr);
  d.ephemeris = make_meeus_ephemeris();
  auto tides = std::make_shared<const SolidEarthTides>();
  d.add(tides);
  const DynamicsEnvironment env = environment_at(d, 1234.0);
  const Vec3d r(1200e3, -6500e3, 1800e3), v(7000, 1000, 1500);
  const Vec3d a = tides->acceleration(d, env, r, v, 1000.0);
  Mat3d g = Mat3d::Zero(), h = Mat3d::Zero();
  tides->add_gradient(d, env, r, v, 1000.0, g, h);
  for (int j = 0; j < 3; ++j) {
    Vec3d dr = Vec3d::Zero();
    dr[j] = 10.0;
    const Vec3d fd = (tides->acceleration(d, env, r + dr, v, 1000.0) - tides->acceleration(d, env, r - dr, v, 1000.0)) / 20.0;
    EXPECT_LT((g.col(j) - fd).norm(), 1e-6 * g.norm()) << j;
  }
  EXPECT_LT(g.norm(), 1e-12);  // a/r ≈ 1e-7/7e6
  // DA: the constant part equals the double model, the first-order part the gradient.
  const auto ctx = da::make_context(1, 6);
  Vec3<da::DA> rd, vd, ad;
  for (int i = 0; i < 3; ++i) {
    rd[i] = da::DA::variable(ctx, i, r[i]);
    vd[i] = da::DA::variable(ctx, 3 + i, v[i]);
    ad[i] = da::DA(ctx, 0.0);
  }
  const da::DA mass(1000.0), dt(0.0);
  DaEvaluation e(env, rd, vd, mass, dt);
  tides->add_acceleration(d, e, ad);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ad[i].cons(), a[i], 1e-13 * a.norm());
    for (int j = 0; j < 3; ++j) {
      std::vector<int> ex(6, 0);
      ex[j] = 1;
      EXPECT_NEAR(ad[i].coefficient(ex), g(i, j), 1e-9 * g.norm());
    }
  }
}

TEST(SolidEarthTides, RefusesLoveNumbersOutsideTheUnitInterval) {
  SolidEarthTideSettings s;
  s.k22 = std::nan("");
  try {
    SolidEarthTides t(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "solid Earth tides: Love number k22 must lie in [0, 1]");
  }
  s.k22 = 0.302;
  s.k30 = -0.1;
  EXPECT_THROW(SolidEarthTides{s}, InputError);
}

}  // namespace
