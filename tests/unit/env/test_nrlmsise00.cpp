// The NRLMSISE-00 atmosphere as the truth model uses it: the model input built from an epoch, an
// Earth-fixed position and the space-weather table, checked against inputs worked out by hand
// (the place from ERFA's eraGd2gc, the inverse of the routine the code uses; day of year, UT and
// local solar time from the calendar; indices read from the file's lines, see
// test_space_weather.cpp). The model's own numbers are checked in
// tests/validation/leo_nrlmsise00_reference.cpp against the distribution's reference outputs.
#include <erfa.h>
#include <erfam.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "sk/core/error.hpp"
#include "sk/env/nrlmsise00.hpp"

namespace sk {
namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;

std::shared_ptr<const SpaceWeatherTable> snapshot() {
  static const auto t = std::make_shared<const SpaceWeatherTable>(
      SpaceWeatherTable::read(std::string(SK_SHARED_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2_snapshot_20200224.txt"));
  return t;
}

TEST(Nrlmsise00Atmosphere, BuildsTheModelInputFromEpochPlaceAndSpaceWeather) {
  const Nrlmsise00Atmosphere atmosphere(snapshot());
  double xyz[3];
  ASSERT_EQ(eraGd2gc(ERFA_WGS84, 30.0 * deg, 51.6 * deg, 420e3, xyz), 0);
  const Vec3d r(xyz[0], xyz[1], xyz[2]);
  // 2020-02-22 is day 31 + 22 = 53; 12:30 UT = 45000 s; local solar time 12.5 h + 30°/15 = 14.5 h.
  const Epoch t = Epoch::from_calendar(2020, 2, 22, 12, 30);
  const Nrlmsise00Input in = atmosphere.input_at(t, r);
  EXPECT_EQ(in.day_of_year, 53);
  EXPECT_NEAR(in.seconds_of_day, 45000.0, 1e-5);  // the MJD's double resolution, ~1 µs
  EXPECT_NEAR(in.altitude_km, 420.0, 1e-9);
  EXPECT_NEAR(in.latitude_deg, 51.6, 1e-11);
  EXPECT_NEAR(in.longitude_deg, 30.0, 1e-11);
  EXPECT_NEAR(in.local_solar_time_h, 14.5, 1e-9);
  EXPECT_EQ(in.f107, 72.6);
  EXPECT_EQ(in.f107a, 72.7);
  EXPECT_EQ(in.ap, 10.0);
  const std::array<double, 7> ap{10.0, 8.0, 8.0, 8.0, 15.0, 11.75, 11.125};
  EXPECT_EQ(in.ap_history, ap);

  // The density is the model's drag density (with anomalous O) for that input and the ap history.
  Nrlmsise00Input by_hand = in;
  by_hand.seconds_of_day = 45000.0;
  by_hand.altitude_km = 420.0;
  by_hand.latitude_deg = 51.6;
  by_hand.longitude_deg = 30.0;
  by_hand.local_solar_time_h = 14.5;
  const double expected = nrlmsise00(by_hand, Nrlmsise00Switches::ap_history()).mass_density_with_anomalous_o;
  EXPECT_NEAR(atmosphere.density(t, r) / expected, 1.0, 1e-9);
  // Solar minimum (F10.7 ≈ 72) at 420 km: of order 1e-12 kg/m³ (Picone et al. 2002 Fig. 1 range).
  EXPECT_GT(expected, 5e-13);
  EXPECT_LT(expected, 5e-12);
  // Leap-year day numbers: 2020-03-01 is day 61, 2020-12-31 day 366.
  EXPECT_EQ(atmosphere.input_at(Epoch::from_calendar(2020, 3, 1, 6), r).day_of_year, 61);
  EXPECT_EQ(atmosphere.input_at(Epoch::from_calendar(2019, 12, 31, 6), r).day_of_year, 365);
}

TEST(Nrlmsise00, RefusesNonFiniteAndOutOfDomainInputs) {
  Nrlmsise00Input in;
  in.altitude_km = 400.0;
  EXPECT_NO_THROW((void)nrlmsise00(in));
  Nrlmsise00Input bad = in;
  bad.altitude_km = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)nrlmsise00(bad), NumericalError);
  bad = in;
  bad.altitude_km = -1.0;
  EXPECT_THROW((void)nrlmsise00(bad), NumericalError);
  bad = in;
  bad.day_of_year = 0;
  EXPECT_THROW((void)nrlmsise00(bad), NumericalError);
  bad = in;
  bad.f107 = 0.0;
  EXPECT_THROW((void)nrlmsise00(bad), NumericalError);
  bad = in;
  bad.ap_history[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)nrlmsise00(bad, Nrlmsise00Switches::ap_history()), NumericalError);
}

}  // namespace
}  // namespace sk
