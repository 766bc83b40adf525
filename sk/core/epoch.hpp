// Epoch: an instant of time, kept as a TAI day number plus seconds within the day, so that decades
// keep sub-nanosecond resolution. Conversions between UTC (with leap seconds), TAI, TT, TDB and UT1
// go through ERFA (eraUtctai, eraTaiutc, eraDtdb, ...); parsing and printing of ISO-8601 and the CCSDS
// ASCII time codes A (calendar) and B (day of year), CCSDS 301.0-B-4 §3.5.
#pragma once

#include <compare>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace sk {

enum class TimeScale { UTC, TAI, TT, TDB, UT1 };

std::string_view to_string(TimeScale scale);
// Accepts the CCSDS names (UTC, TAI, TT, TDB, UT1; also TDT for TT). Throws InputError otherwise.
TimeScale parse_time_scale(std::string_view name);

struct CalendarTime {
  int year = 2000;
  int month = 1;
  int day = 1;
  int hour = 0;
  int minute = 0;
  double second = 0.0;  // may reach 60.x inside a UTC leap second
};

class Epoch {
 public:
  // J2000.0 = 2000-01-01T12:00:00 TT.
  Epoch();

  // From a two-part Julian date in the given scale (ERFA convention: jd1 + jd2). For UT1, dut1 is
  // UT1 − UTC in seconds (0 when no EOP is available).
  static Epoch from_jd(double jd1, double jd2, TimeScale scale, double dut1 = 0.0);
  static Epoch from_mjd(double mjd, TimeScale scale, double dut1 = 0.0);
  static Epoch from_calendar(const CalendarTime& c, TimeScale scale = TimeScale::UTC,
                             double dut1 = 0.0);
  static Epoch from_calendar(int year, int month, int day, int hour = 0, int minute = 0,
                             double second = 0.0, TimeScale scale = TimeScale::UTC);
  // Seconds elapsed since J2000.0 in TT (the usual independent variable of ephemerides).
  static Epoch from_tt_seconds_since_j2000(double seconds);

  // Parses "YYYY-MM-DDThh:mm:ss[.fff][Z]", "YYYY-DDDThh:mm:ss[.fff][Z]" (also with a space instead
  // of 'T', and date-only forms). Throws InputError naming the text on malformed input.
  static Epoch parse(std::string_view text, TimeScale scale = TimeScale::UTC);

  // Two-part Julian date in the given scale: first part holds the day boundary (…  .5), the second
  // the fraction, as ERFA routines expect.
  std::pair<double, double> jd(TimeScale scale, double dut1 = 0.0) const;
  double mjd(TimeScale scale, double dut1 = 0.0) const;
  // Julian centuries of TT since J2000.0.
  double julian_centuries_tt() const;
  double tt_seconds_since_j2000() const;

  CalendarTime calendar(TimeScale scale = TimeScale::UTC, int decimals = 3) const;
  // "2010-03-01T10:00:00.000" (CCSDS ASCII A, ISO-8601 without zone suffix).
  std::string to_iso(TimeScale scale = TimeScale::UTC, int decimals = 3) const;
  // "2010-060T10:00:00.000" (CCSDS ASCII B).
  std::string to_doy(TimeScale scale = TimeScale::UTC, int decimals = 3) const;

  // TAI − UTC at this instant (leap seconds), seconds.
  double tai_minus_utc() const;
  // TDB − TT at this instant, seconds, geocentric (eraDtdb, the full Fairhead & Bretagnon series:
  // ~8 µs per call). It changes by < 1.2 µs per hour and is linear over an hour to better than a
  // nanosecond, so a caller converting many nearby instants can evaluate it sparsely and interpolate.
  double tdb_minus_tt() const;

  Epoch operator+(double seconds) const;
  Epoch operator-(double seconds) const { return *this + (-seconds); }
  Epoch& operator+=(double seconds) { return *this = *this + seconds; }
  Epoch& operator-=(double seconds) { return *this = *this + (-seconds); }
  // Elapsed seconds (SI, TAI) from other to this.
  double operator-(const Epoch& other) const;

  friend bool operator==(const Epoch& a, const Epoch& b) = default;
  friend auto operator<=>(const Epoch& a, const Epoch& b) = default;

  // Raw representation: TAI modified Julian day number and seconds within that day, [0, 86400).
  std::int64_t tai_mjd_day() const { return day_; }
  double tai_seconds_of_day() const { return sec_; }
  static Epoch from_tai_parts(std::int64_t mjd_day, double seconds_of_day);

 private:
  void normalise();
  std::int64_t day_;  // TAI MJD day number
  double sec_;        // TAI seconds within the day
};

}  // namespace sk
