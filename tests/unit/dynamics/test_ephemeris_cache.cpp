// The interpolated Sun/Moon ephemeris of the force models against the ephemeris it wraps.
#include <gtest/gtest.h>

#include <random>

#include "sk/dynamics/ephemeris_cache.hpp"

namespace {

using namespace sk;

TEST(CachedSunMoonEphemeris, ReproducesMeeusToBelowAMetreOverAYear) {
  const std::shared_ptr<const SunMoonEphemeris> meeus = make_meeus_ephemeris();
  const Epoch t0 = Epoch::from_calendar(2023, 1, 1);
  const CachedSunMoonEphemeris cached(meeus, t0, t0 + 365 * 86400.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> when(0.0, 365 * 86400.0);
  double worst_moon = 0, worst_sun = 0;
  for (int k = 0; k < 2000; ++k) {
    const Epoch t = t0 + when(rng);
    worst_moon = std::max(worst_moon, (cached.moon(t) - meeus->moon(t)).norm());
    worst_sun = std::max(worst_sun, (cached.sun(t) - meeus->sun(t)).norm());
  }
  // The Moon's perturbation of a GEO orbit changes by 1e-13 m/s² per metre of Moon position, so a
  // metre is irrelevant; the 8-point interpolation over 2 h nodes should reach well below it
  // (r (ωh)^8/8! ≈ 1e-5 m for the mean motion alone; Meeus' short-period terms add more).
  EXPECT_LT(worst_moon, 1.0) << worst_moon;
  EXPECT_LT(worst_sun, 10.0) << worst_sun;  // the Sun is 400× farther: 10 m is 7e-11 relative
  RecordProperty("moon_m", std::to_string(worst_moon));
  RecordProperty("sun_m", std::to_string(worst_sun));
}

}  // namespace
