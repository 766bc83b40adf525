// Analytic Sun/Moon series against the real JPL DE440 (1999-11-22 … 2000-06-01) and DE405
// (2002-12-16 … 2004-02-05) records in ../shared/data, sampled daily: maximum angular and distance
// errors of Montenbruck & Gill's low-precision series (§3.3.2) and of Meeus ch. 25 / ch. 47.
// The tolerances are the accuracies the sources claim, widened only where stated below.
#include <erfa.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "sk/core/constants.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/env/jpl_ephemeris.hpp"

namespace sk {
namespace {

double angle(const Vec3d& a, const Vec3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

struct Worst {
  double angle = 0.0;     // rad
  double distance = 0.0;  // m, |  |r| − |r_DE|  |
  void update(const Vec3d& model, const Vec3d& truth) {
    angle = std::max(angle, sk::angle(model, truth));
    distance = std::max(distance, std::abs(model.norm() - truth.norm()));
  }
};

struct Errors {
  Worst lp_sun, lp_moon, meeus_sun, meeus_moon, erfa_moon98;
};

Errors measure(const std::string& file) {
  const JplEphemeris de =
      JplEphemeris::read(std::string(SK_SHARED_DATA_DIR) + "/ephemerides/" + file);
  Errors e;
  const double span = de.end() - de.start();
  for (double dt = 0.0; dt <= span; dt += 86400.0) {
    const Epoch t = de.start() + dt;
    const Vec3d sun = de.position(Body::Sun, Body::Earth, t);
    const Vec3d moon = de.position(Body::Moon, Body::Earth, t);
    e.lp_sun.update(sun_position_low_precision(t), sun);
    e.lp_moon.update(moon_position_low_precision(t), moon);
    e.meeus_sun.update(sun_position_meeus(t), sun);
    e.meeus_moon.update(moon_position_meeus(t), moon);
    const auto [jd1, jd2] = t.jd(TimeScale::TDB);
    double pv[2][3];
    eraMoon98(jd1, jd2, pv);
    e.erfa_moon98.update(Vec3d(pv[0][0], pv[0][1], pv[0][2]) * constants::astronomical_unit, moon);
  }
  auto line = [](const char* name, const Worst& w) {
    std::printf("  %-22s max angle %8.3f arcsec  max |dr| %9.3f km\n", name,
                w.angle / constants::arcsec, w.distance / 1e3);
  };
  std::printf("%s, daily over %.0f days:\n", file.c_str(), span / 86400.0);
  line("M&G low-precision Sun", e.lp_sun);
  line("M&G low-precision Moon", e.lp_moon);
  line("Meeus ch.25 Sun", e.meeus_sun);
  line("Meeus ch.47 Moon", e.meeus_moon);
  line("ERFA eraMoon98", e.erfa_moon98);
  return e;
}

void check(const Errors& e) {
  constexpr double arcsec = constants::arcsec;
  constexpr double arcmin = 60.0 * arcsec;
  // M&G §3.3.2: Sun to ~1′ (the series neglects perturbations by the planets and the Moon's
  // displacement of the Earth from the EMB, ~6″), distance to 0.01 % (≈ 15000 km).
  EXPECT_LT(e.lp_sun.angle, 1.0 * arcmin);
  EXPECT_LT(e.lp_sun.distance, 1.5e7);
  // M&G: Moon to "several arcminutes" and ~500 km.
  EXPECT_LT(e.lp_moon.angle, 6.0 * arcmin);
  EXPECT_LT(e.lp_moon.distance, 500e3);
  // Meeus ch. 25 with the Appendix III VSOP87 truncation: ~1″ (Meeus ch. 32 on the truncation);
  // R to ~3e-6 AU (≈ 450 km) — the truncated R series drops terms below 2.6e-7 AU each.
  EXPECT_LT(e.meeus_sun.angle, 1.0 * arcsec);
  EXPECT_LT(e.meeus_sun.distance, 450e3);
  // Meeus ch. 47 claims ~10″ in longitude and 4″ in latitude. Measured excursions reach 18″ in
  // the DE440 span; ERFA's independent eraMoon98 (the same series) shows the same excursions to
  // within 1.5″, so they belong to the truncated series, not to this implementation. Tolerance
  // 20″ for the series, and the agreement with ERFA to 1.5″ is asserted as well. Distance: 50 km.
  EXPECT_LT(e.meeus_moon.angle, 20.0 * arcsec);
  EXPECT_LT(std::abs(e.meeus_moon.angle - e.erfa_moon98.angle), 1.5 * arcsec);
  EXPECT_LT(e.meeus_moon.distance, 50e3);
}

TEST(EphemerisVsDe, De440) { check(measure("linux_p1550p2650.440")); }
TEST(EphemerisVsDe, De405) { check(measure("unxp0003.405")); }

// The three SunMoonEphemeris implementations agree with each other at the level of the weakest
// (low precision), at one epoch inside the DE405 file.
TEST(EphemerisVsDe, FactoriesAgree) {
  const auto jpl =
      make_jpl_ephemeris(std::string(SK_SHARED_DATA_DIR) + "/ephemerides/unxp0003.405");
  const auto meeus = make_meeus_ephemeris();
  const auto low = make_low_precision_ephemeris();
  const Epoch t = Epoch::from_calendar(2003, 7, 1, 12, 0, 0.0, TimeScale::TDB);
  EXPECT_LT(angle(meeus->moon(t), jpl->moon(t)), 20.0 * constants::arcsec);
  EXPECT_LT(angle(low->moon(t), jpl->moon(t)), 6.0 * 60.0 * constants::arcsec);
  EXPECT_LT(angle(meeus->sun(t), jpl->sun(t)), 1.0 * constants::arcsec);
  EXPECT_LT(angle(low->sun(t), jpl->sun(t)), 60.0 * constants::arcsec);
}

}  // namespace
}  // namespace sk
