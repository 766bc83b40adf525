// Epoch: TAI day + seconds of day; time scales through ERFA (eraDat for leap seconds, eraDtdb for
// TDB). UTC is handled as (UTC MJD day, UTC seconds of day) where a day that ends with a leap second
// is 86401 s long, so 23:59:60.x is represented exactly and never rounded into the next day.
#include "sk/core/epoch.hpp"

#include <erfa.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk {

namespace {

constexpr double day_s = 86400.0;
constexpr double tt_minus_tai = 32.184;      // s, exact by definition (IAU 1991)
constexpr std::int64_t mjd_j2000_day = 51544;  // J2000.0 = MJD 51544.5 TT
constexpr double j2000_tai_seconds_of_day = 43200.0 - tt_minus_tai;

// Proleptic Gregorian calendar <-> MJD by integer arithmetic (H. Hinnant, "chrono-Compatible
// Low-Level Date Algorithms"); exact for every representable day.
std::int64_t mjd_from_civil(std::int64_t y, int m, int d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;
  const std::int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const std::int64_t days_since_1970 = era * 146097 + doe - 719468;
  return days_since_1970 + 40587;
}

struct CivilDate {
  int year, month, day;
};

CivilDate civil_from_mjd(std::int64_t mjd) {
  std::int64_t z = mjd - 40587 + 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t y = yoe + era * 400;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  const int d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  const int m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  return {static_cast<int>(y + (m <= 2)), m, d};
}

bool is_leap_year(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(int y, int m) {
  static constexpr int n[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return (m == 2 && is_leap_year(y)) ? 29 : n[m - 1];
}

// TAI − UTC (s) at UTC day `mjd` and fraction `fd` of that day, from ERFA's leap-second table.
// Before 1960 ERFA has no UTC and returns 0 with a "dubious year" status, accepted here (UTC = TAI).
double tai_minus_utc_at(std::int64_t mjd, double fd) {
  const CivilDate c = civil_from_mjd(mjd);
  double dat = 0.0;
  const int status = eraDat(c.year, c.month, c.day, fd, &dat);
  if (status < 0)
    throw InputError("UTC date " + std::to_string(c.year) + "-" + std::to_string(c.month) + "-" +
                     std::to_string(c.day) + " rejected by ERFA eraDat (status " +
                     std::to_string(status) + ")");
  return dat;
}

// Length in SI seconds of UTC day `mjd`: 86400 plus the leap second inserted at its end, if any.
double utc_day_length(std::int64_t mjd) {
  return day_s + (tai_minus_utc_at(mjd + 1, 0.0) - tai_minus_utc_at(mjd, 1.0));
}

struct DaySeconds {
  std::int64_t day;
  double sec;
};

// Brings seconds into [0, 86400) by moving whole days; refuses non-finite input.
DaySeconds normalised(std::int64_t day, double sec) {
  if (!std::isfinite(sec)) throw NumericalError("non-finite seconds in Epoch");
  if (sec < 0.0 || sec >= day_s) {
    const double k = std::floor(sec / day_s);
    day += static_cast<std::int64_t>(k);
    sec -= k * day_s;
  }
  // floor() above can leave sec == 86400 (or a hair below 0) after rounding.
  if (sec >= day_s) {
    sec -= day_s;
    ++day;
  }
  if (sec < 0.0) {
    sec += day_s;
    --day;
  }
  return {day, sec};
}

// Splits an ERFA two-part JD into an MJD day number and a day fraction in [0, 1) without losing the
// resolution of either part (both subtractions below are exact in IEEE arithmetic).
struct DayFraction {
  std::int64_t day;
  double fa, fb;  // fraction = fa + fb, kept in two parts for precision
};

DayFraction split_jd(double jd1, double jd2) {
  if (!std::isfinite(jd1) || !std::isfinite(jd2))
    throw NumericalError("non-finite Julian date in Epoch");
  const double a = jd1 - constants::mjd_offset;
  const double da = std::floor(a);
  const double db = std::floor(jd2);
  return {static_cast<std::int64_t>(da) + static_cast<std::int64_t>(db), a - da, jd2 - db};
}

// UTC (day, seconds of day up to the day's length) -> TAI.
DaySeconds utc_to_tai(std::int64_t day, double utc_sec) {
  const double dat = tai_minus_utc_at(day, std::clamp(utc_sec / day_s, 0.0, 1.0));
  return normalised(day, utc_sec + dat);
}

// TAI -> UTC (day, seconds of day, inside a leap second possibly in [86400, 86401)).
DaySeconds tai_to_utc(std::int64_t tai_day, double tai_sec) {
  std::int64_t d = tai_day;
  double u = tai_sec - tai_minus_utc_at(tai_day, std::clamp(tai_sec / day_s, 0.0, 1.0));
  if (u < 0.0) {
    --d;
    u += day_s;
  }
  // At most a couple of corrections: the guess is off by at most one day near a day boundary.
  for (int iter = 0; iter < 6; ++iter) {
    const double dat = tai_minus_utc_at(d, std::clamp(u / day_s, 0.0, 1.0));
    u = static_cast<double>(tai_day - d) * day_s + tai_sec - dat;
    if (u < 0.0) {
      --d;
      continue;
    }
    if (u >= utc_day_length(d)) {
      ++d;
      continue;
    }
    return {d, u};
  }
  throw NumericalError("TAI to UTC conversion did not settle");
}

// TDB − TT (s) at the given two-part date, geocentric (ERFA eraDtdb with observer at the geocentre,
// where the UT1 argument drops out).
double dtdb_geocentric(double jd1, double jd2) {
  return eraDtdb(jd1, jd2, jd2 - std::floor(jd2), 0.0, 0.0, 0.0);
}

std::pair<double, double> jd_of(DaySeconds ds, double day_length = day_s) {
  return {constants::mjd_offset + static_cast<double>(ds.day), ds.sec / day_length};
}

// Scale-specific (day, seconds of day, length of that day).
struct ScaleDay {
  std::int64_t day;
  double sec;
  double length;
};

ScaleDay in_scale(std::int64_t tai_day, double tai_sec, TimeScale scale, double dut1) {
  switch (scale) {
    case TimeScale::TAI:
      return {tai_day, tai_sec, day_s};
    case TimeScale::TT: {
      const DaySeconds tt = normalised(tai_day, tai_sec + tt_minus_tai);
      return {tt.day, tt.sec, day_s};
    }
    case TimeScale::TDB: {
      const DaySeconds tt = normalised(tai_day, tai_sec + tt_minus_tai);
      const auto [j1, j2] = jd_of(tt);
      const DaySeconds tdb = normalised(tt.day, tt.sec + dtdb_geocentric(j1, j2));
      return {tdb.day, tdb.sec, day_s};
    }
    case TimeScale::UTC: {
      const DaySeconds utc = tai_to_utc(tai_day, tai_sec);
      return {utc.day, utc.sec, utc_day_length(utc.day)};
    }
    case TimeScale::UT1: {
      // UT1 = UTC + (UT1 − UTC) as a continuous count, as ERFA eraUtcut1 does.
      const DaySeconds utc = tai_to_utc(tai_day, tai_sec);
      const double dat = static_cast<double>(tai_day - utc.day) * day_s + tai_sec - utc.sec;
      const DaySeconds ut1 = normalised(tai_day, tai_sec - dat + dut1);
      return {ut1.day, ut1.sec, day_s};
    }
  }
  throw Error("unknown time scale");
}

// (day, seconds of day) read in `scale` -> TAI. For UTC the seconds may reach the day's length.
DaySeconds to_tai(std::int64_t day, double sec, TimeScale scale, double dut1) {
  switch (scale) {
    case TimeScale::TAI:
      return normalised(day, sec);
    case TimeScale::TT:
      return normalised(day, sec - tt_minus_tai);
    case TimeScale::TDB: {
      // TT = TDB − (TDB − TT); the periodic term changes by < 1e-13 s over the 1.7 ms offset, so two
      // fixed-point passes are exact to double precision.
      const DaySeconds tdb = normalised(day, sec);
      DaySeconds tt = tdb;
      for (int i = 0; i < 2; ++i) {
        const auto [j1, j2] = jd_of(tt);
        tt = normalised(tdb.day, tdb.sec - dtdb_geocentric(j1, j2));
      }
      return normalised(tt.day, tt.sec - tt_minus_tai);
    }
    case TimeScale::UTC: {
      if (sec >= 0.0 && sec < utc_day_length(day)) return utc_to_tai(day, sec);
      const DaySeconds utc = normalised(day, sec);
      return utc_to_tai(utc.day, utc.sec);
    }
    case TimeScale::UT1: {
      // A UT1 instant has no leap seconds; the UTC it corresponds to is UT1 − dut1.
      const DaySeconds utc = normalised(day, sec - dut1);
      return utc_to_tai(utc.day, utc.sec);
    }
  }
  throw Error("unknown time scale");
}

std::string upper(std::string_view s) {
  std::string r(s);
  for (char& ch : r) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return r;
}

[[noreturn]] void malformed(std::string_view text, const std::string& why) {
  throw InputError("malformed epoch '" + std::string(text) + "': " + why +
                   " (expected YYYY-MM-DDThh:mm:ss[.f][Z] or YYYY-DDDThh:mm:ss[.f][Z])");
}

// Reads exactly n decimal digits at position pos.
int read_digits(std::string_view text, std::string_view s, std::size_t& pos, std::size_t n,
                const char* what) {
  if (pos + n > s.size()) malformed(text, std::string("truncated ") + what);
  int v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const char ch = s[pos + i];
    if (ch < '0' || ch > '9') malformed(text, std::string("non-digit in ") + what);
    v = v * 10 + (ch - '0');
  }
  pos += n;
  return v;
}

std::size_t count_digits(std::string_view s, std::size_t pos) {
  std::size_t n = 0;
  while (pos + n < s.size() && s[pos + n] >= '0' && s[pos + n] <= '9') ++n;
  return n;
}

void check_decimals(int decimals) {
  if (decimals < 0 || decimals > 12)
    throw InputError("Epoch printing: decimals must be in 0..12, got " + std::to_string(decimals));
}

struct RoundedTime {
  CivilDate date;
  std::int64_t mjd;
  int hour, minute, whole_second;  // whole_second may be 60 in a leap second
  std::int64_t fraction_units;     // fraction of the second in units of 10^-decimals
  int decimals;
};

RoundedTime rounded_time(const ScaleDay& sd, int decimals) {
  check_decimals(decimals);
  std::int64_t day = sd.day;
  double whole = std::floor(sd.sec);
  const double scale = std::pow(10.0, decimals);
  auto units = static_cast<std::int64_t>(std::llround((sd.sec - whole) * scale));
  const auto unit_max = static_cast<std::int64_t>(std::llround(scale));
  if (units >= unit_max) {
    units -= unit_max;
    whole += 1.0;
  }
  if (whole >= sd.length) {
    whole -= sd.length;
    ++day;
  }
  auto is = static_cast<std::int64_t>(whole);
  RoundedTime r{civil_from_mjd(day), day, 0, 0, 0, units, decimals};
  if (is >= 86400) {  // inside a UTC leap second
    r.hour = 23;
    r.minute = 59;
    r.whole_second = static_cast<int>(60 + (is - 86400));
  } else {
    r.hour = static_cast<int>(is / 3600);
    r.minute = static_cast<int>((is % 3600) / 60);
    r.whole_second = static_cast<int>(is % 60);
  }
  return r;
}

std::string time_of_day_text(const RoundedTime& r) {
  std::string s = fmt::format("{:02d}:{:02d}:{:02d}", r.hour, r.minute, r.whole_second);
  if (r.decimals > 0) s += fmt::format(".{:0{}d}", r.fraction_units, r.decimals);
  return s;
}

std::string date_text(int y) {
  if (y < 0 || y > 9999)
    throw InputError("Epoch printing: year " + std::to_string(y) + " outside 0000..9999");
  return fmt::format("{:04d}", y);
}

}  // namespace

std::string_view to_string(TimeScale scale) {
  switch (scale) {
    case TimeScale::UTC: return "UTC";
    case TimeScale::TAI: return "TAI";
    case TimeScale::TT: return "TT";
    case TimeScale::TDB: return "TDB";
    case TimeScale::UT1: return "UT1";
  }
  return "?";
}

TimeScale parse_time_scale(std::string_view name) {
  const std::string u = upper(name);
  if (u == "UTC") return TimeScale::UTC;
  if (u == "TAI") return TimeScale::TAI;
  if (u == "TT" || u == "TDT") return TimeScale::TT;
  if (u == "TDB") return TimeScale::TDB;
  if (u == "UT1") return TimeScale::UT1;
  throw InputError("", 0, "TIME_SYSTEM",
                   "unknown time scale '" + std::string(name) + "' (expected UTC, TAI, TT, TDB, UT1)");
}

Epoch::Epoch() : day_(mjd_j2000_day), sec_(j2000_tai_seconds_of_day) {}

void Epoch::normalise() {
  const DaySeconds ds = normalised(day_, sec_);
  day_ = ds.day;
  sec_ = ds.sec;
}

Epoch Epoch::from_tai_parts(std::int64_t mjd_day, double seconds_of_day) {
  Epoch e;
  e.day_ = mjd_day;
  e.sec_ = seconds_of_day;
  e.normalise();
  return e;
}

Epoch Epoch::from_jd(double jd1, double jd2, TimeScale scale, double dut1) {
  const DayFraction df = split_jd(jd1, jd2);
  DaySeconds tai{};
  if (scale == TimeScale::UTC) {
    // ERFA quasi-JD: on a day with a leap second the fraction counts 86401 s.
    std::int64_t day = df.day;
    double f = df.fa + df.fb;
    if (f >= 1.0) {
      f -= 1.0;
      ++day;
    }
    tai = to_tai(day, f * utc_day_length(day), scale, dut1);
  } else {
    tai = to_tai(df.day, df.fa * day_s + df.fb * day_s, scale, dut1);
  }
  return from_tai_parts(tai.day, tai.sec);
}

Epoch Epoch::from_mjd(double mjd, TimeScale scale, double dut1) {
  if (!std::isfinite(mjd)) throw NumericalError("non-finite MJD in Epoch::from_mjd");
  const double whole = std::floor(mjd);
  return from_jd(constants::mjd_offset + whole, mjd - whole, scale, dut1);
}

Epoch Epoch::from_calendar(const CalendarTime& c, TimeScale scale, double dut1) {
  const std::string text = std::to_string(c.year) + "-" + std::to_string(c.month) + "-" +
                           std::to_string(c.day) + " " + std::to_string(c.hour) + ":" +
                           std::to_string(c.minute) + ":" + std::to_string(c.second);
  auto bad = [&](const std::string& why) {
    throw InputError("invalid calendar time " + text + " " + std::string(to_string(scale)) + ": " +
                     why);
  };
  if (c.month < 1 || c.month > 12) bad("month out of range");
  if (c.day < 1 || c.day > days_in_month(c.year, c.month)) bad("day out of range");
  if (c.hour < 0 || c.hour > 23) bad("hour out of range");
  if (c.minute < 0 || c.minute > 59) bad("minute out of range");
  if (!std::isfinite(c.second) || c.second < 0.0) bad("second out of range");
  const std::int64_t mjd = mjd_from_civil(c.year, c.month, c.day);
  const double sod = c.hour * 3600.0 + c.minute * 60.0 + c.second;
  double limit = 60.0;
  if (scale == TimeScale::UTC && c.hour == 23 && c.minute == 59)
    limit += utc_day_length(mjd) - day_s;  // leap second: 23:59:60.x is a valid UTC time
  if (c.second >= limit) bad("second out of range (no leap second at this time)");
  const DaySeconds tai = to_tai(mjd, sod, scale, dut1);
  return from_tai_parts(tai.day, tai.sec);
}

Epoch Epoch::from_calendar(int year, int month, int day, int hour, int minute, double second,
                           TimeScale scale) {
  return from_calendar(CalendarTime{year, month, day, hour, minute, second}, scale, 0.0);
}

Epoch Epoch::from_tt_seconds_since_j2000(double seconds) {
  if (!std::isfinite(seconds)) throw NumericalError("non-finite TT seconds in Epoch");
  // Whole days first so that the seconds part keeps its full resolution.
  const double days = std::floor(seconds / day_s);
  return from_tai_parts(mjd_j2000_day + static_cast<std::int64_t>(days),
                        j2000_tai_seconds_of_day + (seconds - days * day_s));
}

Epoch Epoch::parse(std::string_view text, TimeScale scale) {
  std::string_view s = text;
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (s.empty()) malformed(text, "empty string");
  if (s.back() == 'Z' || s.back() == 'z') s.remove_suffix(1);

  std::size_t pos = 0;
  if (count_digits(s, 0) != 4) malformed(text, "year must have four digits");
  CalendarTime c;
  c.year = read_digits(text, s, pos, 4, "year");
  if (pos >= s.size() || s[pos] != '-') malformed(text, "expected '-' after the year");
  ++pos;
  const std::size_t nd = count_digits(s, pos);
  if (nd == 3) {  // CCSDS ASCII B: day of year
    const int doy = read_digits(text, s, pos, 3, "day of year");
    if (doy < 1 || doy > (is_leap_year(c.year) ? 366 : 365))
      malformed(text, "day of year out of range");
    const CivilDate d = civil_from_mjd(mjd_from_civil(c.year, 1, 1) + doy - 1);
    c.month = d.month;
    c.day = d.day;
  } else if (nd == 2) {  // CCSDS ASCII A / ISO-8601 calendar date
    c.month = read_digits(text, s, pos, 2, "month");
    if (pos >= s.size() || s[pos] != '-') malformed(text, "expected '-' after the month");
    ++pos;
    if (count_digits(s, pos) != 2) malformed(text, "day must have two digits");
    c.day = read_digits(text, s, pos, 2, "day");
    if (c.month < 1 || c.month > 12) malformed(text, "month out of range");
    if (c.day < 1 || c.day > days_in_month(c.year, c.month)) malformed(text, "day out of range");
  } else {
    malformed(text, "expected MM-DD or DDD after the year");
  }

  if (pos < s.size()) {
    if (s[pos] != 'T' && s[pos] != 't' && s[pos] != ' ')
      malformed(text, "expected 'T' between date and time");
    ++pos;
    if (count_digits(s, pos) != 2) malformed(text, "hour must have two digits");
    c.hour = read_digits(text, s, pos, 2, "hour");
    if (pos >= s.size() || s[pos] != ':') malformed(text, "expected hh:mm");
    ++pos;
    if (count_digits(s, pos) != 2) malformed(text, "minute must have two digits");
    c.minute = read_digits(text, s, pos, 2, "minute");
    if (pos < s.size()) {
      if (s[pos] != ':') malformed(text, "expected ':' before the seconds");
      ++pos;
      if (count_digits(s, pos) != 2) malformed(text, "seconds must have two digits");
      const std::size_t start = pos;
      pos += 2;
      if (pos < s.size()) {
        if (s[pos] != '.') malformed(text, "unexpected characters after the seconds");
        ++pos;
        const std::size_t nf = count_digits(s, pos);
        if (nf == 0) malformed(text, "no digits after the decimal point");
        pos += nf;
        if (pos != s.size()) malformed(text, "unexpected characters after the seconds");
      }
      c.second = std::strtod(std::string(s.substr(start, pos - start)).c_str(), nullptr);
    }
    if (c.hour > 23) malformed(text, "hour out of range");
    if (c.minute > 59) malformed(text, "minute out of range");
  }
  try {
    return from_calendar(c, scale, 0.0);
  } catch (const InputError& e) {
    malformed(text, e.what());
  }
}

std::pair<double, double> Epoch::jd(TimeScale scale, double dut1) const {
  const ScaleDay sd = in_scale(day_, sec_, scale, dut1);
  return {constants::mjd_offset + static_cast<double>(sd.day), sd.sec / sd.length};
}

double Epoch::mjd(TimeScale scale, double dut1) const {
  const ScaleDay sd = in_scale(day_, sec_, scale, dut1);
  return static_cast<double>(sd.day) + sd.sec / sd.length;
}

double Epoch::julian_centuries_tt() const {
  return tt_seconds_since_j2000() / (day_s * 36525.0);
}

double Epoch::tt_seconds_since_j2000() const {
  return static_cast<double>(day_ - mjd_j2000_day) * day_s + (sec_ - j2000_tai_seconds_of_day);
}

CalendarTime Epoch::calendar(TimeScale scale, int decimals) const {
  const RoundedTime r = rounded_time(in_scale(day_, sec_, scale, 0.0), decimals);
  return {r.date.year,  r.date.month, r.date.day, r.hour, r.minute,
          r.whole_second + static_cast<double>(r.fraction_units) / std::pow(10.0, r.decimals)};
}

std::string Epoch::to_iso(TimeScale scale, int decimals) const {
  const RoundedTime r = rounded_time(in_scale(day_, sec_, scale, 0.0), decimals);
  return fmt::format("{}-{:02d}-{:02d}T{}", date_text(r.date.year), r.date.month, r.date.day,
                     time_of_day_text(r));
}

std::string Epoch::to_doy(TimeScale scale, int decimals) const {
  const RoundedTime r = rounded_time(in_scale(day_, sec_, scale, 0.0), decimals);
  const std::int64_t doy = r.mjd - mjd_from_civil(r.date.year, 1, 1) + 1;
  return fmt::format("{}-{:03d}T{}", date_text(r.date.year), doy, time_of_day_text(r));
}

double Epoch::tai_minus_utc() const {
  const DaySeconds utc = tai_to_utc(day_, sec_);
  return static_cast<double>(day_ - utc.day) * day_s + (sec_ - utc.sec);
}

double Epoch::tdb_minus_tt() const {
  const DaySeconds tt = normalised(day_, sec_ + tt_minus_tai);
  const auto [j1, j2] = jd_of(tt);
  return dtdb_geocentric(j1, j2);
}

Epoch Epoch::operator+(double seconds) const {
  if (!std::isfinite(seconds)) throw NumericalError("non-finite time step added to Epoch");
  return from_tai_parts(day_, sec_ + seconds);
}

double Epoch::operator-(const Epoch& other) const {
  return static_cast<double>(day_ - other.day_) * day_s + (sec_ - other.sec_);
}

}  // namespace sk
