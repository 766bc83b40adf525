// CSSI SpaceWeather-All v1.2 reader and the NRLMSISE-00 inputs (see space_weather.hpp).

#include "sk/env/space_weather.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <string_view>

#include "sk/core/error.hpp"
#include "sk/core/input_file.hpp"

namespace sk {

namespace {

// Columns of a daily record, from the file's own FORMAT line
// (I4,I3,I3,I5,I3,8I3,I4,8I4,I4,F4.1,I2,I4,F6.1,I2,5F6.1): 0-based start and width.
struct Column {
  const char* name;
  std::size_t start, width;
};
constexpr Column col_year{"year", 0, 4}, col_month{"month", 4, 3}, col_day{"day", 7, 3};
constexpr std::size_t ap_start = 46, ap_width = 4;  // the eight 3-hourly ap after the Kp sum
constexpr Column col_ap_daily{"Ap (daily)", 78, 4};
constexpr Column col_f107_adj{"F10.7 (adjusted)", 92, 6}, col_ctr81_adj{"Ctr81 (adjusted)", 100, 6};
constexpr Column col_f107_obs{"F10.7 (observed)", 112, 6}, col_ctr81_obs{"Ctr81 (observed)", 118, 6};
constexpr Column col_lst81_obs{"Lst81 (observed)", 124, 6};
constexpr std::size_t record_length = 130;

// Days from 1970-01-01 of a proleptic Gregorian date (H. Hinnant's civil-days algorithm).
long days_from_civil(int y, int m, int d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}
constexpr long mjd_of_1970 = 40587;

int days_in_month(int y, int m) {
  static constexpr int n[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  return m == 2 && leap ? 29 : n[m - 1];
}

class RecordParser {
 public:
  RecordParser(const std::string& source, int line, std::string_view text)
      : source_(source), line_(line), text_(text) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw InputError(source_, line_, field, message);
  }

  std::string_view field(const Column& c) const {
    std::string_view f = text_.substr(c.start, c.width);
    while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
    while (!f.empty() && f.back() == ' ') f.remove_suffix(1);
    if (f.empty()) fail(c.name, "is blank");
    return f;
  }

  long integer(const Column& c, long lo, long hi) const {
    const std::string_view f = field(c);
    long v = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || end != f.data() + f.size()) fail(c.name, "'" + excerpt(f) + "' is not an integer");
    if (v < lo || v > hi)
      fail(c.name, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }

  double real(const Column& c, double lo, double hi) const {
    const std::string_view f = field(c);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || end != f.data() + f.size()) fail(c.name, "'" + excerpt(f) + "' is not a number");
    if (!std::isfinite(v)) fail(c.name, "'" + excerpt(f) + "' is not finite");
    if (v < lo || v > hi) fail(c.name, excerpt(f) + " is outside [" + fmt(lo) + ", " + fmt(hi) + "]");
    return v;
  }

 private:
  static std::string fmt(double x) {
    std::string s = std::to_string(x);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
  }
  const std::string& source_;
  int line_;
  std::string_view text_;
};

// Plausible ranges: ap and Ap are 0–400 by definition (Bartels' scale); the observed F10.7 has
// ranged 50–460 sfu since 1947, so (0, 1000] refuses only garbage.
SpaceWeatherDay parse_record(const std::string& source, int line, std::string_view text, bool predicted) {
  if (text.size() < record_length)
    throw InputError(source, line, "",
                     "truncated record: " + std::to_string(text.size()) + " characters, a daily record has " +
                         std::to_string(record_length));
  const RecordParser p(source, line, text);
  SpaceWeatherDay d;
  d.year = static_cast<int>(p.integer(col_year, 1900, 2200));
  d.month = static_cast<int>(p.integer(col_month, 1, 12));
  d.day = static_cast<int>(p.integer(col_day, 1, days_in_month(d.year, d.month)));
  d.mjd = days_from_civil(d.year, d.month, d.day) + mjd_of_1970;
  static const char* ap_names[8] = {"ap 00-03 h", "ap 03-06 h", "ap 06-09 h", "ap 09-12 h",
                                    "ap 12-15 h", "ap 15-18 h", "ap 18-21 h", "ap 21-24 h"};
  for (std::size_t i = 0; i < 8; ++i)
    d.ap3h[i] = static_cast<double>(p.integer({ap_names[i], ap_start + ap_width * i, ap_width}, 0, 400));
  d.ap_daily = static_cast<double>(p.integer(col_ap_daily, 0, 400));
  d.f107_adjusted = p.real(col_f107_adj, 1e-3, 1000.0);
  d.f107_adjusted_ctr81 = p.real(col_ctr81_adj, 1e-3, 1000.0);
  d.f107_observed = p.real(col_f107_obs, 1e-3, 1000.0);
  d.f107_observed_ctr81 = p.real(col_ctr81_obs, 1e-3, 1000.0);
  d.f107_observed_lst81 = p.real(col_lst81_obs, 1e-3, 1000.0);
  d.predicted = predicted;
  d.line = line;
  return d;
}

std::string iso_date(const SpaceWeatherDay& d) {
  char b[16];
  std::snprintf(b, sizeof b, "%04d-%02d-%02d", d.year, d.month, d.day);
  return b;
}

}  // namespace

SpaceWeatherTable SpaceWeatherTable::read(const std::string& path) {
  return parse(read_text_file(path, max_space_weather_bytes, "space weather"), path);
}

SpaceWeatherTable SpaceWeatherTable::parse(const std::string& text, const std::string& source) {
  if (const std::size_t bad = find_invalid_utf8(text); bad != std::string_view::npos)
    throw InputError(source, 0, "", "not a text file (invalid UTF-8 at byte " + std::to_string(bad) + ")");
  SpaceWeatherTable table;
  table.source_ = source;
  enum class Section { none, observed, daily_predicted, skipped };
  Section section = Section::none;
  std::string section_name;
  bool seen_datatype = false, seen_observed = false;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    std::string_view line(text.data() + pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    if (!seen_datatype) {
      if (line.substr(0, 8) != "DATATYPE" || line.find("CssiSpaceWeather") == std::string_view::npos)
        throw InputError(source, line_number, "DATATYPE",
                         "not a CSSI space weather file (the first line that is not a comment must be 'DATATYPE CssiSpaceWeather', found '" +
                             excerpt(line) + "')");
      seen_datatype = true;
      continue;
    }
    if (line.substr(0, 6) == "BEGIN ") {
      if (section != Section::none)
        throw InputError(source, line_number, std::string(line.substr(6)), "BEGIN inside section " + section_name);
      section_name = std::string(line.substr(6));
      while (!section_name.empty() && section_name.back() == ' ') section_name.pop_back();
      section = section_name == "OBSERVED"          ? Section::observed
                : section_name == "DAILY_PREDICTED" ? Section::daily_predicted
                                                    : Section::skipped;
      if (section == Section::observed) seen_observed = true;
      if (section == Section::daily_predicted && !seen_observed)
        throw InputError(source, line_number, "DAILY_PREDICTED", "comes before the OBSERVED section");
      continue;
    }
    if (line.substr(0, 4) == "END ") {
      std::string name(line.substr(4));
      while (!name.empty() && name.back() == ' ') name.pop_back();
      if (section == Section::none || name != section_name)
        throw InputError(source, line_number, name, "END without a matching BEGIN");
      section = Section::none;
      continue;
    }
    if (section == Section::none) continue;  // VERSION, UPDATED, NUM_..., MONTHLY_FIT_TYPE
    if (section == Section::skipped) continue;
    SpaceWeatherDay d = parse_record(source, line_number, line, section == Section::daily_predicted);
    if (!table.days_.empty()) {
      const SpaceWeatherDay& prev = table.days_.back();
      if (d.mjd != prev.mjd + 1)
        throw InputError(source, line_number, "date",
                         iso_date(d) + (d.mjd <= prev.mjd ? " does not follow " : " leaves a gap after ") + iso_date(prev) +
                             " (line " + std::to_string(prev.line) + "): days must follow each other");
    }
    table.days_.push_back(d);
  }
  if (!seen_datatype) throw InputError(source, 0, "", "empty file: not a CSSI space weather file");
  if (section != Section::none)
    throw InputError(source, line_number, section_name, "the file ends inside section " + section_name + " (truncated?)");
  if (table.days_.size() < 4)
    throw InputError(source, 0, "OBSERVED",
                     "holds " + std::to_string(table.days_.size()) +
                         " daily records; NRLMSISE-00 needs at least 4 (the previous day's flux and 57 h of ap)");
  return table;
}

const SpaceWeatherDay& SpaceWeatherTable::day_at(const Epoch& t) const {
  const long mjd = static_cast<long>(std::floor(t.mjd(TimeScale::UTC)));
  const long i = mjd - days_.front().mjd;
  if (i < 0 || i >= static_cast<long>(days_.size()))
    throw InputError(source_, 0, "",
                     "no space weather for " + t.to_iso(TimeScale::UTC, 0) + " UTC: the file covers " +
                         iso_date(days_.front()) + " to " + iso_date(days_.back()));
  return days_[static_cast<std::size_t>(i)];
}

Epoch SpaceWeatherTable::first_epoch() const {
  return Epoch::from_mjd(static_cast<double>(days_.front().mjd + 3), TimeScale::UTC);
}

Epoch SpaceWeatherTable::last_epoch() const {
  return Epoch::from_mjd(static_cast<double>(days_.back().mjd + 1), TimeScale::UTC) - 1.0;
}

Nrlmsise00SpaceWeather SpaceWeatherTable::nrlmsise00_inputs(const Epoch& t, bool allow_predicted) const {
  const double mjd = t.mjd(TimeScale::UTC);
  if (!std::isfinite(mjd)) throw NumericalError("space weather: non-finite epoch");
  const long day = static_cast<long>(std::floor(mjd));
  const long i = day - days_.front().mjd;
  if (i < 3 || i >= static_cast<long>(days_.size()))
    throw InputError(source_, 0, "",
                     "no space weather for " + t.to_iso(TimeScale::UTC, 0) + " UTC: NRLMSISE-00 inputs are defined from " +
                         first_epoch().to_iso(TimeScale::UTC, 0) + " to " + iso_date(days_.back()) +
                         " 24:00 UTC (the file's days " + iso_date(days_.front()) + " to " + iso_date(days_.back()) +
                         ", less the 3 days of ap history and previous-day flux)");
  const auto at = [&](long k) -> const SpaceWeatherDay& { return days_[static_cast<std::size_t>(k)]; };
  Nrlmsise00SpaceWeather w;
  const SpaceWeatherDay& today = at(i);
  const SpaceWeatherDay& yesterday = at(i - 1);
  w.f107 = yesterday.f107_observed;
  w.f107a = today.f107_observed_ctr81;
  w.ap[0] = today.ap_daily;
  bool predicted = today.predicted || yesterday.predicted;
  // 3-hour slots counted from the first day of the file; the slot containing t and its history.
  const double hours = (mjd - static_cast<double>(day)) * 24.0;
  const long slot = i * 8 + std::min(7L, static_cast<long>(std::floor(hours / 3.0)));
  const auto ap_slot = [&](long s) {
    const SpaceWeatherDay& d = at(s / 8);
    predicted = predicted || d.predicted;
    return d.ap3h[static_cast<std::size_t>(s % 8)];
  };
  for (int k = 0; k < 4; ++k) w.ap[1 + k] = ap_slot(slot - k);
  double sum12_33 = 0.0, sum36_57 = 0.0;
  for (int k = 4; k < 12; ++k) sum12_33 += ap_slot(slot - k);
  for (int k = 12; k < 20; ++k) sum36_57 += ap_slot(slot - k);
  w.ap[5] = sum12_33 / 8.0;
  w.ap[6] = sum36_57 / 8.0;
  w.uses_predictions = predicted;
  if (predicted && !allow_predicted)
    throw InputError(source_, 0, "",
                     "the space weather at " + t.to_iso(TimeScale::UTC, 0) +
                         " UTC comes from the predicted section, and observed data were required");
  return w;
}

Nrlmsise00SpaceWeather SpaceWeatherTable::planning_inputs(const Epoch& planning_day) const {
  const long day = static_cast<long>(std::floor(planning_day.mjd(TimeScale::UTC)));
  const long i = day - 1 - days_.front().mjd;
  if (i < 0 || i >= static_cast<long>(days_.size()))
    throw InputError(source_, 0, "",
                     "no space weather known on " + planning_day.to_iso(TimeScale::UTC, 0) +
                         " UTC: the planning inputs need the previous day, the file covers " + iso_date(days_.front()) +
                         " to " + iso_date(days_.back()));
  const SpaceWeatherDay& known = days_[static_cast<std::size_t>(i)];
  Nrlmsise00SpaceWeather w;
  w.f107 = known.f107_observed;
  w.f107a = known.f107_observed_lst81;
  w.ap.fill(known.ap_daily);
  w.uses_predictions = known.predicted;
  return w;
}

}  // namespace sk
