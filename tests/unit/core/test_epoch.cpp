// Tests of sk::Epoch. Truths: ERFA's own UTC/TAI/TT routines called directly (eraDtf2d, eraUtctai,
// eraTaitt, eraD2dtf), the IERS leap-second table in shared/data/UTC-TAI.history, the Astronomical
// Almanac's two-term TDB − TT series, and exact definitions (TT − TAI = 32.184 s).
#include <erfa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/epoch.hpp"
#include "sk/core/error.hpp"

namespace sk {
namespace {

// Seconds between two ERFA two-part JDs, computed part by part to keep precision.
double seconds_between(double a1, double a2, double b1, double b2) {
  return ((a1 - b1) + (a2 - b2)) * 86400.0;
}

TEST(Epoch, DefaultIsJ2000TT) {
  const Epoch e;
  const auto [j1, j2] = e.jd(TimeScale::TT);
  EXPECT_EQ(j1 + j2, 2451545.0);
  EXPECT_EQ(e.tt_seconds_since_j2000(), 0.0);
  EXPECT_EQ(e.to_iso(TimeScale::TT), "2000-01-01T12:00:00.000");
  // 2000-01-01 12:00 TT = 11:58:55.816 UTC (TAI − UTC = 32 s, TT − TAI = 32.184 s): exact.
  EXPECT_EQ(e.to_iso(TimeScale::UTC), "2000-01-01T11:58:55.816");
}

TEST(Epoch, IsoRoundTripAndFormats) {
  const Epoch e = Epoch::parse("2010-03-01T10:00:00.125Z");
  EXPECT_EQ(e.to_iso(), "2010-03-01T10:00:00.125");
  EXPECT_EQ(e.to_doy(), "2010-060T10:00:00.125");
  EXPECT_EQ(Epoch::parse("2010-060T10:00:00.125"), e);
  EXPECT_EQ(Epoch::parse("2010-03-01 10:00:00.125"), e);
  EXPECT_EQ(Epoch::parse("  2010-03-01T10:00:00.125  "), e);
  EXPECT_EQ(Epoch::parse("2010-03-01"), Epoch::parse("2010-03-01T00:00:00"));
  EXPECT_EQ(Epoch::parse("2010-03-01T10:00"), Epoch::parse("2010-03-01T10:00:00.000"));
  EXPECT_EQ(e.to_iso(TimeScale::UTC, 0), "2010-03-01T10:00:00");
  EXPECT_EQ(e.to_iso(TimeScale::UTC, 6), "2010-03-01T10:00:00.125000");
  // Leap-year day of year: 2004-366 is 31 December.
  EXPECT_EQ(Epoch::parse("2004-366T12:00:00").to_iso(), "2004-12-31T12:00:00.000");
}

TEST(Epoch, RoundingCarriesIntoNextDay) {
  const Epoch e = Epoch::parse("2010-12-31T23:59:59.9996");
  EXPECT_EQ(e.to_iso(TimeScale::UTC, 3), "2011-01-01T00:00:00.000");
  EXPECT_EQ(e.to_iso(TimeScale::UTC, 4), "2010-12-31T23:59:59.9996");
}

TEST(Epoch, MalformedStringsNameTheText) {
  const char* bad[] = {"",
                       "2010-13-01T00:00:00",
                       "2010-02-30T00:00:00",
                       "2010-02-01T24:00:00",
                       "2010-02-01T23:60:00",
                       "2010-02-01T23:59:60",  // no leap second that day
                       "2010-02-01T23:59:5",
                       "2010-02-01X23:59:59",
                       "10-02-01T23:59:59",
                       "2010-367T00:00:00",
                       "2010-000T00:00:00",
                       "2010-02-01T23:59:59.",
                       "2010-02-01T23:59:59.5x",
                       "2010-02-01T23:59:59ZZ",
                       "2010/02/01",
                       "garbage"};
  for (const char* text : bad) {
    try {
      (void)Epoch::parse(text);
      ADD_FAILURE() << "accepted malformed epoch '" << text << "'";
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find("'" + std::string(text) + "'"), std::string::npos)
          << err.what();
    }
  }
}

TEST(Epoch, ParseTimeScaleNames) {
  EXPECT_EQ(parse_time_scale("UTC"), TimeScale::UTC);
  EXPECT_EQ(parse_time_scale("tai"), TimeScale::TAI);
  EXPECT_EQ(parse_time_scale("TDT"), TimeScale::TT);
  EXPECT_EQ(parse_time_scale("TDB"), TimeScale::TDB);
  EXPECT_EQ(parse_time_scale("UT1"), TimeScale::UT1);
  EXPECT_THROW(parse_time_scale("GPS"), InputError);
  for (TimeScale s : {TimeScale::UTC, TimeScale::TAI, TimeScale::TT, TimeScale::TDB, TimeScale::UT1})
    EXPECT_EQ(parse_time_scale(to_string(s)), s);
}

// The 2016-12-31 leap second: 23:59:60 exists in UTC and is one SI second long.
TEST(Epoch, LeapSecond2016) {
  const Epoch before = Epoch::parse("2016-12-31T23:59:59");
  const Epoch leap = Epoch::parse("2016-12-31T23:59:60.5");
  const Epoch after = Epoch::parse("2017-01-01T00:00:00");
  EXPECT_DOUBLE_EQ(leap - before, 1.5);
  EXPECT_DOUBLE_EQ(after - before, 2.0);
  EXPECT_EQ(leap.to_iso(), "2016-12-31T23:59:60.500");
  EXPECT_EQ(leap.to_doy(), "2016-366T23:59:60.500");
  EXPECT_EQ(leap.to_iso(TimeScale::TAI), "2017-01-01T00:00:36.500");
  EXPECT_DOUBLE_EQ(before.tai_minus_utc(), 36.0);
  EXPECT_DOUBLE_EQ(after.tai_minus_utc(), 37.0);
  // Rounding inside the leap second stays inside it; rounding at its end goes to the next day.
  EXPECT_EQ((before + 1.9996).to_iso(), "2017-01-01T00:00:00.000");
  EXPECT_EQ((before + 1.9994).to_iso(), "2016-12-31T23:59:60.999");
  const CalendarTime c = leap.calendar(TimeScale::UTC);
  EXPECT_EQ(c.hour, 23);
  EXPECT_EQ(c.minute, 59);
  EXPECT_DOUBLE_EQ(c.second, 60.5);
}

// Every leap second of the IERS table (shared/data/UTC-TAI.history, 1972 onwards): TAI − UTC just
// after 0h UTC of each listed date equals the tabulated value and the previous day is one less.
TEST(Epoch, LeapSecondsMatchIersHistoryFile) {
  std::ifstream in(std::string(SK_SHARED_DATA_DIR) + "/UTC-TAI.history");
  ASSERT_TRUE(in) << "cannot open UTC-TAI.history";
  const char* months[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                          "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  std::string line;
  int year = 0, checked = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first)) continue;
    // Lines look like " 1999  Jan.  1.- 2006  Jan.  1    32s" or "       Jul.  1 - 1973 ...".
    std::string month_token;
    if (std::isdigit(static_cast<unsigned char>(first[0])) && first.size() == 4) {
      year = std::stoi(first);
      ls >> month_token;
    } else {
      month_token = first;
    }
    if (year < 1972) continue;
    int month = 0;
    for (int i = 0; i < 12; ++i)
      if (month_token.rfind(months[i], 0) == 0) month = i + 1;
    if (month == 0) continue;
    const std::size_t s_pos = line.rfind("s");
    const std::size_t num_start = line.find_last_of(' ', s_pos) + 1;
    const double dat = std::stod(line.substr(num_start, s_pos - num_start));
    const std::string buf = std::to_string(year) + (month < 10 ? "-0" : "-") +
                            std::to_string(month) + "-01T00:00:00";
    const Epoch e = Epoch::parse(buf);
    EXPECT_DOUBLE_EQ(e.tai_minus_utc(), dat) << buf;
    if (year > 1972 || month > 1) {
      EXPECT_DOUBLE_EQ((e - 1.0).tai_minus_utc(), dat - 1.0) << buf;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 28);  // 10 s in 1972 through 37 s in 2017
}

// Random instants 1972-2030: UTC calendar -> TAI JD agrees with ERFA's eraDtf2d + eraUtctai, and
// TT with eraTaitt. Tolerance 2 µs: ERFA's single-double quasi-JD fraction carries ~1e-16 d
// rounding plus the printing of the random seconds; the point is agreement of leap-second and scale
// logic, where an error would be ≥ 1 ms.
TEST(Epoch, UtcTaiTtAgreeWithErfa) {
  std::mt19937_64 rng(20261212);
  std::uniform_int_distribution<int> year(1972, 2030), month(1, 12), day(1, 28), hour(0, 23),
      minute(0, 59);
  std::uniform_real_distribution<double> second(0.0, 59.999);
  for (int i = 0; i < 2000; ++i) {
    const int y = year(rng), mo = month(rng), d = day(rng), h = hour(rng), mi = minute(rng);
    const double s = second(rng);
    double u1 = 0, u2 = 0, t1 = 0, t2 = 0, tt1 = 0, tt2 = 0;
    ASSERT_GE(eraDtf2d("UTC", y, mo, d, h, mi, s, &u1, &u2), 0);
    ASSERT_GE(eraUtctai(u1, u2, &t1, &t2), 0);
    ASSERT_EQ(eraTaitt(t1, t2, &tt1, &tt2), 0);
    const Epoch e = Epoch::from_calendar(y, mo, d, h, mi, s, TimeScale::UTC);
    const auto [a1, a2] = e.jd(TimeScale::TAI);
    EXPECT_NEAR(seconds_between(a1, a2, t1, t2), 0.0, 2e-6);
    const auto [b1, b2] = e.jd(TimeScale::TT);
    EXPECT_NEAR(seconds_between(b1, b2, tt1, tt2), 0.0, 2e-6);
    // And back: the UTC quasi-JD equals ERFA's.
    const auto [c1, c2] = e.jd(TimeScale::UTC);
    EXPECT_NEAR(seconds_between(c1, c2, u1, u2), 0.0, 2e-6);
  }
}

// Printing agrees with ERFA's eraD2dtf (which rounds the same way, to the given decimals).
TEST(Epoch, PrintingAgreesWithErfaD2dtf) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mjd(41317.0, 62000.0);
  for (int i = 0; i < 500; ++i) {
    const Epoch e = Epoch::from_mjd(mjd(rng), TimeScale::TAI);
    const auto [u1, u2] = e.jd(TimeScale::UTC);
    int y, mo, d, ihmsf[4];
    ASSERT_GE(eraD2dtf("UTC", 3, u1, u2, &y, &mo, &d, ihmsf), 0);
    char buf[40];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03d", y, mo, d, ihmsf[0],
                  ihmsf[1], ihmsf[2], ihmsf[3]);
    EXPECT_EQ(e.to_iso(TimeScale::UTC, 3), buf);
  }
}

// TDB − TT against the Astronomical Almanac's approximation
// 0.001657 sin g + 0.000014 sin 2g, g = 357.53° + 0.98560028° (JD − 2451545), good to ~30 µs.
TEST(Epoch, TdbMinusTtMatchesAlmanacSeries) {
  for (double mjd = 44000.0; mjd < 62000.0; mjd += 137.3) {
    const Epoch e = Epoch::from_mjd(mjd, TimeScale::TT);
    const auto [tt1, tt2] = e.jd(TimeScale::TT);
    const auto [tdb1, tdb2] = e.jd(TimeScale::TDB);
    const double g = (357.53 + 0.98560028 * ((tt1 - 2451545.0) + tt2)) * constants::deg;
    const double expected = 0.001657 * std::sin(g) + 0.000014 * std::sin(2 * g);
    EXPECT_NEAR(seconds_between(tdb1, tdb2, tt1, tt2), expected, 50e-6) << mjd;
    // From TDB back to the same instant: the inverse iteration is exact to ~1 ps.
    const Epoch back = Epoch::from_jd(tdb1, tdb2, TimeScale::TDB);
    EXPECT_NEAR(back - e, 0.0, 1e-9);
  }
}

// tdb_minus_tt() is eraDtdb at the instant (truth: ERFA called directly at the TT date), and the
// claim in its comment holds: over one hour it is linear to better than 1 ns (checked at the
// mid-point; the monthly lunar terms make the actual deviation ~1e-10 s).
TEST(Epoch, TdbMinusTtAccessor) {
  for (double mjd = 45000.0; mjd < 62000.0; mjd += 1234.5) {
    const Epoch e = Epoch::from_mjd(mjd, TimeScale::TT);
    const auto [t1, t2] = e.jd(TimeScale::TT);
    EXPECT_NEAR(e.tdb_minus_tt(), eraDtdb(t1, t2, t2 - std::floor(t2), 0, 0, 0), 1e-15);
    const double mid = (e + 1800.0).tdb_minus_tt();
    EXPECT_NEAR(mid, 0.5 * (e.tdb_minus_tt() + (e + 3600.0).tdb_minus_tt()), 1e-9) << mjd;
  }
}

TEST(Epoch, Ut1IsUtcPlusDut1) {
  const Epoch e = Epoch::parse("2004-04-06T07:51:28.386009");
  const double dut1 = -0.4399619;
  const auto [u1, u2] = e.jd(TimeScale::UTC);
  const auto [v1, v2] = e.jd(TimeScale::UT1, dut1);
  EXPECT_NEAR(seconds_between(v1, v2, u1, u2), dut1, 1e-9);
  // ERFA's eraUtcut1 gives the same UT1 (tolerance: double quasi-JD fraction, ~10 ps).
  double w1 = 0, w2 = 0;
  ASSERT_EQ(eraUtcut1(u1, u2, dut1, &w1, &w2), 0);
  EXPECT_NEAR(seconds_between(v1, v2, w1, w2), 0.0, 1e-8);
  EXPECT_NEAR(Epoch::from_jd(v1, v2, TimeScale::UT1, dut1) - e, 0.0, 1e-9);
}

// Sub-microsecond precision across decades: 1 ns steps are resolved 40 years from J2000.
TEST(Epoch, KeepsNanosecondsOverDecades) {
  const Epoch start = Epoch::parse("1990-01-01T00:00:00", TimeScale::TAI);
  const double forty_years = 40.0 * 365.25 * 86400.0;
  const Epoch later = start + forty_years;
  const Epoch later_plus = later + 1e-9;
  EXPECT_NEAR(later_plus - later, 1e-9, 1e-11);  // resolution of seconds-of-day: ~1.5e-11 s
  EXPECT_NEAR(later - start, forty_years, 1e-7);
  // Two-part JD round trip keeps ~10 ps.
  const Epoch t = Epoch::parse("2031-07-14T03:25:17.123456789", TimeScale::TT);
  const auto [j1, j2] = t.jd(TimeScale::TT);
  EXPECT_NEAR(Epoch::from_jd(j1, j2, TimeScale::TT) - t, 0.0, 1e-10);
  EXPECT_EQ(t.to_iso(TimeScale::TT, 9), "2031-07-14T03:25:17.123456789");
}

TEST(Epoch, ArithmeticAndOrdering) {
  const Epoch a = Epoch::parse("2003-06-30T23:00:00");
  const Epoch b = a + 7200.0;
  EXPECT_EQ(b.to_iso(), "2003-07-01T01:00:00.000");
  EXPECT_DOUBLE_EQ(b - a, 7200.0);
  EXPECT_LT(a, b);
  EXPECT_EQ(b - 7200.0, a);
  Epoch c = a;
  c += -86400.0 * 365.0;
  EXPECT_EQ(c.to_iso(), "2002-06-30T23:00:00.000");
  EXPECT_THROW(a + std::nan(""), NumericalError);
  EXPECT_NEAR(Epoch::from_tt_seconds_since_j2000(1e8).tt_seconds_since_j2000(), 1e8, 1e-7);
  EXPECT_NEAR(Epoch::from_mjd(53000.25, TimeScale::TT).mjd(TimeScale::TT), 53000.25, 1e-11);
  EXPECT_NEAR(Epoch::from_mjd(51544.5 + 36525.0, TimeScale::TT).julian_centuries_tt(), 1.0,
              1e-14);
}

}  // namespace
}  // namespace sk
