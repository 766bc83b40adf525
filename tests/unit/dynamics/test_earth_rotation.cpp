// The force models' GCRF→ITRF rotation: the exact chain against ERFA's one-call eraC2t06a, and the
// error the node grid (interpolated precession-nutation and polar motion, exact Earth rotation angle)
// adds, over one year at the GEO radius.
#include <gtest/gtest.h>

#include <erfa.h>

#include <cmath>
#include <random>

#include "sk/core/constants.hpp"
#include "sk/dynamics/earth_rotation.hpp"

namespace {

using namespace sk;

// A smooth, realistic EOP history (amplitudes of the 2003 C04 values: polar motion ≈ 0.3″ with the
// Chandler and annual terms, UT1−UTC drifting ≈ −0.8 ms/day, celestial pole offsets ≈ 0.3 mas).
EarthOrientationSample synthetic_eop(const Epoch& t) {
  const double d = t.mjd(TimeScale::UTC) - 52640.0;
  EarthOrientationSample e;
  e.xp = (0.05 + 0.2 * std::sin(constants::two_pi * d / 433.0)) * constants::arcsec;
  e.yp = (0.35 + 0.2 * std::cos(constants::two_pi * d / 365.25)) * constants::arcsec;
  e.ut1_minus_utc = -0.29 - 0.0008 * d + 0.0003 * std::sin(constants::two_pi * d / 13.66);
  e.dx = 0.3e-3 * constants::arcsec * std::sin(constants::two_pi * d / 400.0);
  e.dy = -0.2e-3 * constants::arcsec;
  return e;
}

TEST(EarthRotation, ExactChainAgreesWithErfaC2t06a) {
  for (int k = 0; k < 20; ++k) {
    const Epoch t = Epoch::from_calendar(2003, 1, 1) + k * 1.7e6;
    EarthOrientationSample eop = synthetic_eop(t);
    eop.dx = eop.dy = 0.0;  // eraC2t06a has no celestial pole offsets
    const Mat3d ours = gcrf_to_itrf_exact(t, eop).rotation;
    const auto [tt1, tt2] = t.jd(TimeScale::TT);
    const auto [u1, u2] = t.jd(TimeScale::UT1, eop.ut1_minus_utc);
    double rc2t[3][3];
    eraC2t06a(tt1, tt2, u1, u2, eop.xp, eop.yp, rc2t);
    double worst = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(ours(i, j) - rc2t[i][j]));
    // eraC2t06a derives X, Y from the bias-precession-nutation matrix, we take them from the series
    // (eraXys06a); IERS 2010 §5.5.4 quotes the two agree to ≈ 1 µas (5e-12 rad).
    EXPECT_LT(worst, 2e-11) << k;
  }
}

TEST(EarthRotation, RateMatchesANumericalDerivative) {
  const Epoch t = Epoch::from_calendar(2003, 7, 1, 3, 0, 0.0);
  const EarthOrientationSample eop = synthetic_eop(t);
  const EarthRotationState s = gcrf_to_itrf_exact(t, eop);
  const Mat3d plus = gcrf_to_itrf_exact(t + 1.0, eop).rotation;
  const Mat3d minus = gcrf_to_itrf_exact(t - 1.0, eop).rotation;
  // Central difference over ±1 s: error ω³·(1 s)²/6 ≈ 6e-14, rounding ≈ 1e-16/1 s. The rate keeps
  // only dERA/dt (see earth_rotation.hpp): precession-nutation adds ≈ 7.7e-12 rad/s (50″/yr) that
  // it neglects by design, so the bound is 1e-11; a wrong sign or scale of the ERA rate gives 1e-4.
  const double diff = ((plus - minus) / 2.0 - s.rotation_rate).cwiseAbs().maxCoeff();
  EXPECT_LT(diff, 1e-11);
  EXPECT_GT(diff, 1e-13);  // and the neglected precession rate is really there
}

TEST(EarthRotation, NodeGridAddsLessThanAMillimetreAtGeoOverAYear) {
  const Epoch t0 = Epoch::from_calendar(2003, 1, 1);
  const Epoch t1 = t0 + 365.0 * 86400.0;
  const EarthRotation cached(t0, t1, synthetic_eop, 21600.0);
  std::mt19937_64 rng(20030101);
  std::uniform_real_distribution<double> when(0.0, t1 - t0);
  const Vec3d r_geo = Vec3d(1.0, 2.0, 0.05).normalized() * 42164e3;
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double s = when(rng);
    const Mat3d exact = gcrf_to_itrf_exact(t0 + s, synthetic_eop(t0 + s)).rotation;
    worst = std::max(worst, ((cached.gcrf_to_itrf(s) - exact) * r_geo).norm());
  }
  // The requirement is ≪ 1 m over a year at GEO. Linear interpolation over 6 h nodes gave 5 cm here
  // (13.66-day nutation term); the cubic leaves 0.2 mm (measured). 1 mm is the bound we document.
  EXPECT_LT(worst, 1e-3) << worst;
  RecordProperty("max_displacement_m", std::to_string(worst));
}

}  // namespace
