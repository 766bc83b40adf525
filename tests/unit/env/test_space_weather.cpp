// The CSSI space-weather reader and the NRLMSISE-00 inputs it derives, against values read by eye
// from the records of the real file (../shared/data/spaceweather, the CSSI snapshot of 2020-02-22):
// the expected numbers below are copied from the printed lines, and the ap averages summed by hand.
#include <gtest/gtest.h>

#include <string>

#include "sk/core/error.hpp"
#include "sk/env/space_weather.hpp"

namespace sk {
namespace {

const SpaceWeatherTable& snapshot() {
  static const SpaceWeatherTable t =
      SpaceWeatherTable::read(std::string(SK_SHARED_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2_snapshot_20200224.txt");
  return t;
}

TEST(SpaceWeather, ReadsObservedAndDailyPredictedDaysOfTheSnapshot) {
  const SpaceWeatherTable& t = snapshot();
  // NUM_OBSERVED_POINTS 22790 and NUM_DAILY_PREDICTED_POINTS 44 in the file's header.
  ASSERT_EQ(t.days().size(), 22790u + 44u);
  const SpaceWeatherDay& first = t.days().front();
  // 1957 10 01 ... 32  27  15   7  22   9  32  22  21 ... 268.0 0 265.2 230.6 269.3 266.6 230.9
  EXPECT_EQ(first.year, 1957);
  EXPECT_EQ(first.mjd, 36112);  // MJD of 1957-10-01
  EXPECT_EQ(first.ap3h[0], 32.0);
  EXPECT_EQ(first.ap3h[7], 22.0);
  EXPECT_EQ(first.ap_daily, 21.0);
  EXPECT_EQ(first.f107_adjusted, 268.0);
  EXPECT_EQ(first.f107_adjusted_ctr81, 265.2);
  EXPECT_EQ(first.f107_observed, 269.3);
  EXPECT_EQ(first.f107_observed_ctr81, 266.6);
  EXPECT_FALSE(first.predicted);
  EXPECT_FALSE(t.days()[22789].predicted);
  EXPECT_TRUE(t.days()[22790].predicted);
  EXPECT_EQ(t.days().back().month, 4);
  EXPECT_EQ(t.days().back().day, 6);
}

// 2020-02-22 12:30 UTC: the 12–15 h slot. From the lines
//   2020 02 20 ... ap   7  15   7   4   7   4   7  18  Ap  9 ... F10.7obs 71.6
//   2020 02 21 ... ap  27  15  15  15   7  15   7   5  Ap 13 ... F10.7obs 72.6
//   2020 02 22 ... ap  15  15   8   8   8   8   8   8  Ap 10 ... F10.7obs 72.6 Ctr81obs 72.7
// ap[1..4] = 8, 8, 8, 15; 12–33 h before: 15 + (5 7 15 7 15 15 15) = 94 → 11.75;
// 36–57 h before: 27 + (18 7 4 7 4 7 15) = 89 → 11.125.
TEST(SpaceWeather, Nrlmsise00InputsFollowTheApHistoryDefinition) {
  const Nrlmsise00SpaceWeather w = snapshot().nrlmsise00_inputs(Epoch::from_calendar(2020, 2, 22, 12, 30));
  EXPECT_EQ(w.f107, 72.6);
  EXPECT_EQ(w.f107a, 72.7);
  EXPECT_EQ(w.ap[0], 10.0);
  EXPECT_EQ(w.ap[1], 8.0);
  EXPECT_EQ(w.ap[2], 8.0);
  EXPECT_EQ(w.ap[3], 8.0);
  EXPECT_EQ(w.ap[4], 15.0);
  EXPECT_EQ(w.ap[5], 11.75);
  EXPECT_EQ(w.ap[6], 11.125);
  EXPECT_FALSE(w.uses_predictions);
  // At 00:10 the current slot is the first of the day and the history reaches two days back:
  // ap[1..4] = 15 (22nd), 5, 7, 15 (21st); 12–33 h: 7 15 15 15 27 (21st, slots 4..0) and 18 7 4
  // (20th, slots 7..5) = 108/8.
  const Nrlmsise00SpaceWeather m = snapshot().nrlmsise00_inputs(Epoch::from_calendar(2020, 2, 22, 0, 10));
  EXPECT_EQ(m.ap[1], 15.0);
  EXPECT_EQ(m.ap[2], 5.0);
  EXPECT_EQ(m.ap[3], 7.0);
  EXPECT_EQ(m.ap[4], 15.0);
  EXPECT_EQ(m.ap[5], 108.0 / 8.0);
}

// Rule 5 of the house: the truth may use observed values; a caller that must not use predictions
// (an observed-only truth) gets a refusal once the inputs reach the predicted section.
TEST(SpaceWeather, MarksAndCanRefusePredictedValues) {
  const Epoch t = Epoch::from_calendar(2020, 2, 24, 12, 0);
  EXPECT_TRUE(snapshot().nrlmsise00_inputs(t).uses_predictions);
  try {
    (void)snapshot().nrlmsise00_inputs(t, false);
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("comes from the predicted section"), std::string::npos) << e.what();
  }
}

TEST(SpaceWeather, RefusesEpochsOutsideTheFile) {
  for (const Epoch& t : {Epoch::from_calendar(1957, 10, 3, 23, 0), Epoch::from_calendar(2020, 4, 7, 0, 0)}) {
    try {
      (void)snapshot().nrlmsise00_inputs(t);
      ADD_FAILURE() << "no refusal at " << t.to_iso();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("no space weather for"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("1957-10-04T00:00:00 to 2020-04-06 24:00 UTC"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW((void)snapshot().nrlmsise00_inputs(Epoch::from_calendar(1957, 10, 4, 0, 0)));
  EXPECT_NO_THROW((void)snapshot().nrlmsise00_inputs(Epoch::from_calendar(2020, 4, 6, 23, 59)));
}

}  // namespace
}  // namespace sk
