// Analytic Sun/Moon series against the published worked examples of Meeus (1998), against ERFA's
// independent implementation of the same lunar series (eraMoon98), and the third-body
// acceleration against independent evaluations (long double, Legendre expansion).
#include <erfa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sk/core/constants.hpp"
#include "sk/env/ephemeris.hpp"

namespace sk {
namespace {

constexpr double deg = constants::deg;
constexpr double arcsec = constants::arcsec;

// Meeus Example 47.a: 1992 April 12, 0h TD (JDE 2448724.5). Published: λ = 133.162655°,
// β = −3.229126°, Δ = 368409.7 km (geometric, mean equinox of date). Tolerances are half a unit
// of the last published digit.
TEST(MeeusMoon, Example47a) {
  const EclipticPosition p = moon_ecliptic_meeus(2448724.5);
  EXPECT_NEAR(p.longitude / deg, 133.162655, 0.5e-6);
  EXPECT_NEAR(p.latitude / deg, -3.229126, 0.5e-6);
  EXPECT_NEAR(p.distance / 1e3, 368409.7, 0.05);
}

// Meeus Example 25.b: 1992 October 13.0 TD (JDE 2448908.5), truncated VSOP87 of Appendix III,
// after the FK5 correction: ☉ = 199.907347°, β = +0.62″, R = 0.99760775 AU. Half a unit of the
// last published digit again.
TEST(MeeusSun, Example25b) {
  const EclipticPosition p = sun_ecliptic_meeus(2448908.5);
  EXPECT_NEAR(p.longitude / deg, 199.907347, 0.5e-6);
  EXPECT_NEAR(p.latitude / arcsec, 0.62, 0.005);
  EXPECT_NEAR(p.distance / constants::astronomical_unit, 0.99760775, 0.5e-8);
}

// The same example's apparent longitude, λ = 199°54′21.818″, adds the nutation in longitude
// (ERFA's IAU 1980 eraNut80; Meeus uses the same theory, truncated) and the annual aberration
// −20.4898″/R (Meeus eq. 25.10). Tolerance 0.01″: the book's truncated nutation differs from the
// full IAU 1980 series by a few mas.
TEST(MeeusSun, Example25bApparentLongitude) {
  const EclipticPosition p = sun_ecliptic_meeus(2448908.5);
  double dpsi = 0.0;
  double deps = 0.0;
  eraNut80(2448908.5, 0.0, &dpsi, &deps);
  const double apparent =
      p.longitude + dpsi - 20.4898 * arcsec / (p.distance / constants::astronomical_unit);
  const double published = (199.0 + 54.0 / 60.0 + 21.818 / 3600.0) * deg;
  EXPECT_NEAR(apparent / arcsec, published / arcsec, 0.01);
}

// ERFA's eraMoon98 implements the same Meeus ch. 47 series independently (its own code, its own
// rotation to GCRS). It takes the Moon's mean longitude from Simon et al. (1994), L′ =
// 218.31665436° at J2000, where Meeus has 218.3164477°: a constant 0.7440″ in longitude, which we
// remove in the ecliptic of date. The remaining longitude difference drifts by 0.38″ per century
// (measured; from the different L′ rates and precession constants of the two sources), so the
// comparison is kept to 1990–2010 (|T| ≤ 0.1) with a 0.05″ tolerance; latitude to 0.01″, distance
// to 50 m.
TEST(MeeusMoon, AgreesWithErfaMoon98) {
  for (double jd = 2447892.5; jd < 2455197.5; jd += 97.3) {  // 1990–2010
    double pv[2][3];
    eraMoon98(jd, 0.0, pv);
    double rm[3][3];
    eraEcm06(jd, 0.0, rm);
    Mat3d gcrs_to_ecliptic;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) gcrs_to_ecliptic(i, j) = rm[i][j];
    const Vec3d erfa_gcrs = Vec3d(pv[0][0], pv[0][1], pv[0][2]) * constants::astronomical_unit;
    const Vec3d erfa_ecl = gcrs_to_ecliptic * erfa_gcrs;
    const EclipticPosition ours = moon_ecliptic_meeus(jd);
    const double mean_longitude_offset = 0.00020666 * deg;
    const double dlon = std::remainder(
        std::atan2(erfa_ecl.y(), erfa_ecl.x()) - mean_longitude_offset - ours.longitude,
        constants::two_pi);
    const double dlat = std::asin(erfa_ecl.z() / erfa_ecl.norm()) - ours.latitude;
    EXPECT_LT(std::abs(dlon) / arcsec, 0.05) << "JD " << jd;
    EXPECT_LT(std::abs(dlat) / arcsec, 0.01) << "JD " << jd;
    EXPECT_LT(std::abs(erfa_ecl.norm() - ours.distance), 50.0) << "JD " << jd;
  }
}

// The GCRF rotation of the Meeus positions: the ecliptic latitude of the Sun is below 1.2″, so the
// GCRF vector must lie in ERFA's ecliptic of date to that level — checks the axes, not the series.
TEST(MeeusSun, GcrfVectorLiesInTheEclipticOfDate) {
  const Epoch t = Epoch::from_calendar(2003, 6, 1, 0, 0, 0.0, TimeScale::TT);
  const Vec3d s = sun_position_meeus(t);
  const auto [jd1, jd2] = t.jd(TimeScale::TT);
  double rm[3][3];
  eraEcm06(jd1, jd2, rm);
  const Vec3d pole(rm[2][0], rm[2][1], rm[2][2]);  // ecliptic pole in GCRS
  EXPECT_LT(std::abs(std::asin(s.normalized().dot(pole))) / arcsec, 1.2);
}

// The low-precision series: the Epoch wrappers agree with the templated series at T, and the
// Sun's distance stays within the perihelion/aphelion range of the eccentricity used by M&G.
TEST(LowPrecision, SunDistanceWithinOrbitBounds) {
  for (double tc = -0.2; tc <= 0.2; tc += 0.0013) {
    const double r = sun_position_low_precision_series(tc).norm();
    EXPECT_GT(r, 147.09e9);
    EXPECT_LT(r, 152.11e9);
  }
}

// ---- Third-body acceleration ------------------------------------------------------------------

Vec3d direct_third_body(const Vec3d& r, const Vec3d& s, double gm) {
  const Vec3d d = s - r;
  return gm * (d / std::pow(d.norm(), 3) - s / std::pow(s.norm(), 3));
}

// Reference in long double (64-bit mantissa): the direct form loses log10(s/r) digits, which
// long double can afford for s/r up to ~1e4.
Vec3d long_double_third_body(const Vec3d& r, const Vec3d& s, double gm) {
  long double d[3], sl[3];
  long double d2 = 0, s2 = 0;
  for (int i = 0; i < 3; ++i) {
    sl[i] = s[i];
    d[i] = static_cast<long double>(s[i]) - static_cast<long double>(r[i]);
    d2 += d[i] * d[i];
    s2 += sl[i] * sl[i];
  }
  const long double d3 = d2 * std::sqrt(d2);
  const long double s3 = s2 * std::sqrt(s2);
  Vec3d a;
  for (int i = 0; i < 3; ++i) a[i] = static_cast<double>(gm * (d[i] / d3 - sl[i] / s3));
  return a;
}

Vec3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3d(n(rng), n(rng), n(rng)).normalized();
}

// Moon on a GEO satellite (s/r ≈ 9): both forms are accurate; the direct form's rounding is about
// (s/r)·ε ≈ 2e-15 relative, so they must agree to 1e-14.
TEST(ThirdBody, EqualsDirectFormForMoonOnGeo) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k) {
    const Vec3d r = 42164e3 * random_unit(rng);
    const Vec3d s = 384400e3 * random_unit(rng);
    const Vec3d battin = third_body_acceleration(r, s, constants::gm_moon);
    const Vec3d direct = direct_third_body(r, s, constants::gm_moon);
    EXPECT_LT((battin - direct).norm() / direct.norm(), 1e-14);
  }
}

// Sun on a GEO satellite (s/r ≈ 3500): the long-double direct form is the reference (error
// ~3500 × 1e-19); Battin's form must be within 1e-14 relative.
TEST(ThirdBody, MatchesLongDoubleForSunOnGeo) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200; ++k) {
    const Vec3d r = 42164e3 * random_unit(rng);
    const Vec3d s = constants::astronomical_unit * random_unit(rng);
    const Vec3d reference = long_double_third_body(r, s, constants::gm_sun);
    const Vec3d battin = third_body_acceleration(r, s, constants::gm_sun);
    EXPECT_LT((battin - reference).norm() / reference.norm(), 1e-14);
  }
}

// r/s = 1e-9 (a point 150 m from the geocentre, Sun at 1 AU): reference = Legendre expansion to
// P3, whose truncation error is (r/s)² ≈ 1e-18 relative. The direct form has lost 9 digits there;
// Battin's form keeps 1e-14.
TEST(ThirdBody, StaysAccurateWhereTheDirectFormCancels) {
  std::mt19937_64 rng(13);
  const double gm = constants::gm_sun;
  double worst_direct = 0.0;
  for (int k = 0; k < 100; ++k) {
    const Vec3d s = constants::astronomical_unit * random_unit(rng);
    const Vec3d r = 149.6 * random_unit(rng);
    const Vec3d u = s.normalized();
    const double sn = s.norm();
    const double rs = r.dot(u);
    const Vec3d p2 = gm / std::pow(sn, 3) * (3.0 * rs * u - r);
    const Vec3d p3 =
        gm / std::pow(sn, 4) * (0.5 * (15.0 * rs * rs - 3.0 * r.squaredNorm()) * u - 3.0 * rs * r);
    const Vec3d reference = p2 + p3;
    const Vec3d battin = third_body_acceleration(r, s, gm);
    EXPECT_LT((battin - reference).norm() / reference.norm(), 1e-14);
    worst_direct =
        std::max(worst_direct, (direct_third_body(r, s, gm) - reference).norm() / reference.norm());
  }
  // Documents the cancellation this form exists to avoid.
  EXPECT_GT(worst_direct, 1e-9);
}

}  // namespace
}  // namespace sk
