// Space weather for thermosphere models: the daily records of the CSSI "SpaceWeather-All" file
// (format v1.2, T.S. Kelso / CSSI; Vallado & Kelso 2005, "Using EOP and space weather data for
// satellite operations", AAS 05-406) and the inputs NRLMSISE-00 takes from them (Picone, Hedin,
// Drob & Aikin 2002, JGR 107(A12) 1468, §2: F10.7 of the previous day, its 81-day centred average,
// the daily Ap and the 3-hourly ap history). The reader lives here, below sk/sim, because the
// force-model builder (sk/sim) loads the file a scenario names, as it does gravity files.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "sk/core/epoch.hpp"

namespace sk {

// Real files are ~3 MB (1957 to today with 30 years of monthly fits).
inline constexpr std::size_t max_space_weather_bytes = std::size_t{64} << 20;

// One day of the file (UTC calendar day). Fluxes in solar flux units (1e-22 W m⁻² Hz⁻¹).
struct SpaceWeatherDay {
  int year = 0, month = 0, day = 0;
  long mjd = 0;                      // UTC modified Julian day of 00:00
  std::array<double, 8> ap3h{};      // 3-hourly ap, 00–03 h, 03–06 h, … 21–24 h UT
  double ap_daily = 0.0;             // daily Ap (mean of the eight)
  double f107_observed = 0.0;        // observed F10.7 (at the Earth–Sun distance of the day)
  double f107_adjusted = 0.0;        // adjusted to 1 AU
  double f107_observed_ctr81 = 0.0;  // 81-day centred average of the observed flux
  double f107_adjusted_ctr81 = 0.0;
  double f107_observed_lst81 = 0.0;  // 81-day trailing average of the observed flux (ending on the day)
  bool predicted = false;            // from the DAILY_PREDICTED section (not observed)
  int line = 0;                      // line in the file, for messages
};

// The NRLMSISE-00 inputs at one instant (Picone et al. 2002; the ap array of its sw[9] = −1 mode).
struct Nrlmsise00SpaceWeather {
  double f107 = 0.0;   // observed F10.7 of the previous UTC day
  double f107a = 0.0;  // 81-day centred average of the observed F10.7, on the current day
  // ap[0] daily Ap of the current day; ap[1] the 3-hour ap of the interval containing t; ap[2..4]
  // those 3, 6 and 9 h before; ap[5] the mean of the eight 3-hour values 12–33 h before; ap[6] the
  // mean of the eight 36–57 h before.
  std::array<double, 7> ap{};
  bool uses_predictions = false;  // some value came from the predicted section
};

class SpaceWeatherTable {
 public:
  // Reads a CSSI SpaceWeather-All v1.2 file: the OBSERVED and DAILY_PREDICTED sections (the
  // monthly sections hold monthly points, not days, and are skipped). Days must follow each other
  // without gap or repetition. Throws InputError naming the file, the line and the field for
  // anything malformed, out of range or not finite.
  static SpaceWeatherTable read(const std::string& path);
  // The same from text already in memory; `source` names it in messages.
  static SpaceWeatherTable parse(const std::string& text, const std::string& source);

  const std::string& source() const { return source_; }
  const std::vector<SpaceWeatherDay>& days() const { return days_; }
  // The day containing t (UTC); throws InputError naming the file and its span outside it.
  const SpaceWeatherDay& day_at(const Epoch& t) const;
  // First and last epochs (the last whole second) at which nrlmsise00_inputs() is defined: it needs
  // 57 h of ap history and the previous day's flux, so the first three days of the file cannot serve.
  Epoch first_epoch() const;
  Epoch last_epoch() const;
  // The NRLMSISE-00 inputs at t. With allow_predicted = false a value from the predicted section is
  // refused (a truth model that must use observed data only).
  Nrlmsise00SpaceWeather nrlmsise00_inputs(const Epoch& t, bool allow_predicted = true) const;
  // What an operator knows on the UTC day of `planning_day` (house rule: a planner sees no future):
  // the previous day's observed F10.7, its trailing 81-day average (Lst81, not the centred Ctr81,
  // which reaches 40 days ahead) and its daily Ap as the whole ap history, to be held constant
  // over a prediction. Throws InputError when the previous day is not in the file.
  Nrlmsise00SpaceWeather planning_inputs(const Epoch& planning_day) const;

 private:
  std::string source_;
  std::vector<SpaceWeatherDay> days_;
};

}  // namespace sk
