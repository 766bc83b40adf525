// SGP4 beyond the verification set (tests/validation/sgp4_verification.cpp covers the improved
// mode): the AFSPC operation mode against python-sgp4 2.15 (Debian python3-sgp4, its pure-Python
// port of the same reference code, sgp4.io.twoline2rv(line1, line2, wgs72, 'a') then
// sgp4.propagation.sgp4), input checks, error reporting, and the TEME → GCRF conversion.
#include <gtest/gtest.h>

#include <vector>

#include <cmath>
#include <limits>

#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/io/tle.hpp"
#include "sk/propagate/sgp4.hpp"

namespace {

using sk::propagate::Sgp4;
using sk::propagate::Sgp4Error;
using sk::propagate::Sgp4Mode;

// Two sets of SGP4-VER.TLE: 23599 (deep space, inclination 6.9°: the Lyddane branch, where the
// modes differ in how the node is wrapped) and 28626 (GEO, 24 h resonant).
const sk::TleElements set_23599 =
    sk::io::parse_tle("1 23599U 95029B   06171.76535463  .00085586  12891-6  12956-2 0  2905",
                      "2 23599   6.9327   0.2849 5782022 274.4436  25.2425  4.47796565123555");
const sk::TleElements set_28626 =
    sk::io::parse_tle("1 28626U 05008A   06176.46683397 -.00000205  00000-0  10000-3 0  2190",
                      "2 28626   0.0019 286.9433 0000335  13.7918  55.6504  1.00270176  4891");

struct Reference {
  double minutes;
  double r[3], v[3];
};

void expect_state(const Sgp4& s, const Reference& ref, const char* what) {
  const auto st = s.at_minutes(ref.minutes);
  ASSERT_EQ(st.error, Sgp4Error::none) << what;
  for (int i = 0; i < 3; ++i) {
    // 1 mm and 1 mm/s, as for the verification set; the references are printed to 1e-9 km.
    EXPECT_NEAR(st.position_km[i], ref.r[i], 1e-6) << what << " t=" << ref.minutes << " r" << i;
    EXPECT_NEAR(st.velocity_km_s[i], ref.v[i], 1e-6) << what << " t=" << ref.minutes << " v" << i;
  }
}

TEST(Sgp4, AfspcModeAgainstPythonSgp4) {
  const Sgp4 a(set_23599, Sgp4Mode::afspc);
  expect_state(a, {0, {9892.637943407, 35.761449691, -1.082288376}, {3.556643236715, 6.456009375102, 0.783610889850}}, "23599 a");
  expect_state(a, {1440, {-4850.703027344, 23699.330188065, 2874.433157314}, {-2.511699509346, -0.874056549536, -0.110165137561}}, "23599 a");
  const Sgp4 geo(set_28626, Sgp4Mode::afspc);
  expect_state(geo, {-4320, {41888.427505907, -4809.470202385, 8.010183225}, {0.350810679438, 3.054691184064, 0.000940828805}}, "28626 a");
  // The same set in improved mode differs by about 1 km at 1440 min (python-sgp4, mode 'i').
  const Sgp4 i(set_23599, Sgp4Mode::improved);
  expect_state(i, {1440, {-4851.706998809, 23699.127855881, 2874.407019507}, {-2.511662457546, -0.874161407982, -0.110177839837}}, "23599 i");
}

TEST(Sgp4, ResonanceIntegrationIsIndependentOfCallOrder) {
  // The reference code caches its integrator state between calls; here each call restarts at the
  // epoch, so the answer at a time cannot depend on what was asked before.
  const Sgp4 s(set_28626);
  const auto first = s.at_minutes(9000.0);
  s.at_minutes(-3000.0);
  s.at_minutes(20000.0);
  const auto again = s.at_minutes(9000.0);
  EXPECT_EQ(first.position_km, again.position_km);
  EXPECT_EQ(first.velocity_km_s, again.velocity_km_s);
  EXPECT_EQ(s.resonance(), 1);
  EXPECT_TRUE(s.deep_space());
}

TEST(Sgp4, TabulatedResonanceGivesTheSameBits) {
  // The restarting integration is the truth here: with the nodes tabulated, every state — on both
  // sides of the epoch, at and next to node epochs (k·720 min, where the division could round), and
  // beyond the table — must be the same to the last bit. A 24 h resonance (28626, GEO) and a 12 h
  // one (08195, Molniya, from SGP4-VER.TLE).
  const sk::TleElements molniya =
      sk::io::parse_tle("1 08195U 75081A   06176.33215444  .00000099  00000-0  11873-3 0   813",
                        "2 08195  64.1586 279.0717 6877146 264.7651  20.2257  2.00491383225656");
  for (const sk::TleElements& set : {set_28626, molniya}) {
    const Sgp4 plain(set);
    Sgp4 tabulated(set);
    tabulated.tabulate_resonance(-20000.0, 60000.0);
    ASSERT_NE(plain.resonance(), 0);
    std::vector<double> times = {-25000.0, -19999.0, -1440.0, -720.0, -0.5, 0.0, 0.5, 719.9999999, 720.0, 1440.0,
                                 1440.0000001, 43200.0, 59999.0, 60000.0, 75000.0};
    for (double k = 1; k < 80; ++k) times.push_back(k * 720.0 * (1.0 - 1e-16));
    for (double t = -20000.0; t < 61000.0; t += 977.31) times.push_back(t);
    for (double t : times) {
      const auto a = plain.at_minutes(t), b = tabulated.at_minutes(t);
      ASSERT_EQ(a.error, b.error) << t;
      EXPECT_EQ(a.position_km, b.position_km) << set.catalog_number << " t=" << t;
      EXPECT_EQ(a.velocity_km_s, b.velocity_km_s) << set.catalog_number << " t=" << t;
    }
  }
}

TEST(Sgp4, RefusesNonFiniteOrOutOfDomainElements) {
  sk::TleElements t = set_23599;
  t.bstar = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Sgp4{t}, sk::InputError);
  t = set_23599;
  t.eccentricity = 1.0;
  EXPECT_THROW(Sgp4{t}, sk::InputError);
  t = set_23599;
  t.mean_motion_rev_per_day = 0;
  EXPECT_THROW(Sgp4{t}, sk::InputError);
  EXPECT_EQ(Sgp4(set_23599).at_minutes(std::numeric_limits<double>::infinity()).error, Sgp4Error::time_not_finite);
}

TEST(Sgp4, StateTemeThrowsWithTheErrorCode) {
  // 28872 of the verification set decays between 50 and 55 min (the reference run's last state is at 50 min) (code 6 in the reference run).
  const sk::TleElements decaying =
      sk::io::parse_tle("1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534",
                        "2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708");
  const Sgp4 s(decaying);
  EXPECT_NO_THROW(s.state_teme(s.epoch() + 60.0 * 50));
  try {
    s.state_teme(s.epoch() + 60.0 * 55);
    FAIL();
  } catch (const sk::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("code 6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("28872"), std::string::npos) << e.what();
  }
}

TEST(Sgp4, GcrfStateIsTheTemeStateRotated) {
  const Sgp4 s(set_28626);
  const sk::Epoch t = s.epoch() + 86400.0 * 3;
  const sk::Vec6d teme = s.state_teme(t);
  const sk::Vec6d gcrf = s.state_gcrf(t);
  // SI units: GEO radius ≈ 42,164 km.
  EXPECT_NEAR(teme.head<3>().norm(), 4.2164e7, 1e5);
  // A rotation between quasi-inertial frames keeps lengths (to rounding: 1e-15 relative).
  EXPECT_NEAR(gcrf.head<3>().norm(), teme.head<3>().norm(), 1e-6);
  EXPECT_NEAR(gcrf.tail<3>().norm(), teme.tail<3>().norm(), 1e-9);
  // TEME and GCRF differ by precession since J2000 (≈ 0.09° in 2006: ≈ 70 km at GEO) — not by nothing.
  EXPECT_GT((gcrf.head<3>() - teme.head<3>()).norm(), 1e4);
  const sk::Vec6d direct = sk::transform_state(teme, sk::Frame::TEME, sk::Frame::GCRF, t);
  EXPECT_LT((direct - gcrf).norm(), 1e-9);
}

}  // namespace

namespace {

// A set from before 1972 (UTC's drifting-rate era, where ERFA cannot convert an instant back to a
// UTC calendar date): found by fuzzing, the initialisation threw a NumericalError there. 08195 of
// the verification set with its epoch moved to 1970.
TEST(Sgp4, EpochBefore1972) {
  sk::io::TleReadOptions no_checksum;
  no_checksum.verify_checksum = false;
  const sk::TleElements old =
      sk::io::parse_tle("1 08195U 75081A   70166.33215444  .00000099  00000-0  11873-3 0   813",
                        "2 08195  64.1586 279.0717 6877146 264.7651  20.2257  2.00491383225656", "", 1,
                        no_checksum);
  EXPECT_EQ(old.epoch_year, 1970);
  const Sgp4 s(old);
  EXPECT_EQ(s.at_minutes(1440).error, Sgp4Error::none);
  // 1970 day 166.33215444 = June 15 (JD 2440752.5) + 0.33215444 d UTC. TAI − UTC then followed the
  // USNO drift formula 4.2131700 s + (MJD − 39126) × 0.002592 s (≈ 8.43 s); 1 ms covers rounding.
  const auto jd = s.epoch().jd(sk::TimeScale::TAI);
  EXPECT_NEAR((jd.first - 2440752.5 + jd.second - 0.33215444) * 86400.0,
              4.2131700 + (40752.33215444 - 39126.0) * 0.002592, 1e-3);
}

}  // namespace
