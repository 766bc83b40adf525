// NRLMSISE-00, the empirical model of the neutral atmosphere from the ground to the exobase
// (Picone, Hedin, Drob & Aikin 2002, "NRLMSISE-00 empirical model of the atmosphere: Statistical
// comparisons and scientific issues", JGR 107(A12) 1468): number densities of He, O, N2, O2, Ar, H,
// N and anomalous (hot) oxygen, total mass density, exospheric and local temperature, as functions
// of day, time, place, F10.7 and Ap. The thermosphere above 72.5 km follows the Bates–Walker
// temperature profile with spline-joined lower thermosphere (MSIS-86, Hedin 1987 JGR 92 4649, whose
// Appendix gives the G(L) expansion and the magnetic-activity functions, eqs. A22–A24); the lower
// and middle atmosphere splines of inverse temperature follow MSISE-90 (Hedin 1991 JGR 96 1159).
// The coefficient tables are in nrlmsise00_coefficients.cpp. For drag, the mass density that
// includes anomalous oxygen (the distribution's GTD7D) is the one to use: Picone et al. 2002 §2.2
// added that species for the drag-derived densities above 500 km.
#pragma once

#include <array>
#include <memory>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/env/space_weather.hpp"

namespace sk {

struct Nrlmsise00Input {
  int day_of_year = 1;             // 1–366 (the model's annual terms use the day only)
  double seconds_of_day = 0.0;     // UT
  double altitude_km = 0.0;        // geodetic altitude, km (0 to about 1000)
  double latitude_deg = 0.0;       // geodetic latitude
  double longitude_deg = 0.0;      // east longitude
  double local_solar_time_h = 0.0; // apparent local solar time, h (the model's own choice:
                                   // seconds_of_day/3600 + longitude/15)
  double f107a = 150.0;            // 81-day average of F10.7 centred on the day
  double f107 = 150.0;             // daily F10.7 of the previous day
  double ap = 4.0;                 // daily magnetic index
  // With switches[9] = −1 the 3-hour history instead of `ap`: daily Ap, ap now, 3, 6 and 9 h
  // before, the means of 12–33 h and 36–57 h before (Nrlmsise00SpaceWeather::ap).
  std::array<double, 7> ap_history{};
};

// The model's 24 switches (index as in the distribution). 0 off, 1 on, 2 main effect off but
// cross terms on; switches[9] = −1 selects the 3-hour ap history. switches[0] (output units)
// is ignored: this implementation always returns SI.
struct Nrlmsise00Switches {
  std::array<int, 24> value{};
  static Nrlmsise00Switches standard();    // all on, daily Ap
  static Nrlmsise00Switches ap_history();  // all on, switches[9] = −1
};

struct Nrlmsise00Output {
  // Number densities, m⁻³.
  double he = 0.0, o = 0.0, n2 = 0.0, o2 = 0.0, ar = 0.0, h = 0.0, n = 0.0, anomalous_o = 0.0;
  double mass_density = 0.0;                   // kg/m³, without anomalous O (GTD7)
  double mass_density_with_anomalous_o = 0.0;  // kg/m³, with it (GTD7D: the drag density)
  double exospheric_temperature = 0.0;         // K
  double temperature = 0.0;                    // K, at the altitude
};

// Evaluates the model. Throws NumericalError for a non-finite input, a negative altitude, a day
// outside 1–366 or a non-positive F10.7.
Nrlmsise00Output nrlmsise00(const Nrlmsise00Input& input,
                            const Nrlmsise00Switches& switches = Nrlmsise00Switches::standard());

// NRLMSISE-00 driven by a space-weather table: the drag density at a place and an instant, with
// the 3-hour ap history (switches[9] = −1) and F10.7 as Nrlmsise00SpaceWeather defines them.
class Nrlmsise00Atmosphere {
 public:
  explicit Nrlmsise00Atmosphere(std::shared_ptr<const SpaceWeatherTable> weather);
  // The model as a planner may use it: the space weather held at what was known on the UTC day of
  // `planning_day` (SpaceWeatherTable::planning_inputs), for every epoch of a prediction.
  static Nrlmsise00Atmosphere frozen_at(std::shared_ptr<const SpaceWeatherTable> weather, const Epoch& planning_day);

  // The model input at t for a position in Earth-fixed axes (m): geodetic WGS-84 place (ERFA),
  // UTC day of year and seconds, local solar time, and the table's indices at t.
  Nrlmsise00Input input_at(const Epoch& t, const Vec3d& r_itrf) const;
  // Mass density including anomalous oxygen, kg/m³. Throws InputError outside the table.
  double density(const Epoch& t, const Vec3d& r_itrf) const;

  const SpaceWeatherTable& weather() const { return *weather_; }

 private:
  std::shared_ptr<const SpaceWeatherTable> weather_;
  bool frozen_ = false;
  Nrlmsise00SpaceWeather frozen_weather_;
};

}  // namespace sk
