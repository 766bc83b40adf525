// Reader and evaluator for JPL DE binary ephemeris files (the "Linux"/"unix" format written by
// JPL's asc2eph: header record, constants record, then Chebyshev coefficient records), after the
// layout of JPL's testeph.f / Standish's "JPL Planetary and Lunar Ephemerides" export notes.
// Positions and velocities are in ICRF (= GCRF) axes, metres and m/s, argument TDB.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"

namespace sk {

enum class Body {
  Mercury,
  Venus,
  Earth,
  Mars,
  Jupiter,
  Saturn,
  Uranus,
  Neptune,
  Pluto,
  Moon,
  Sun,
  EarthMoonBarycenter,
  SolarSystemBarycenter
};

std::string_view to_string(Body body);

class JplEphemeris {
 public:
  // Reads the whole file. Detects the byte order from the header. Throws InputError naming the
  // file on a missing, truncated or inconsistent file.
  static JplEphemeris read(const std::string& path);
  // Reads only the records covering [first, last] (TDB), for large files.
  static JplEphemeris read(const std::string& path, const Epoch& first, const Epoch& last);

  // State of target relative to center: position (m) and velocity (m/s), ICRF axes. Throws
  // InputError when t lies outside the loaded records.
  Vec6d state(Body target, Body center, const Epoch& t) const;
  Vec3d position(Body target, Body center, const Epoch& t) const;
  // Same at a two-part TDB Julian date (jd1 + jd2, ERFA convention). Converting an Epoch to TDB
  // (eraDtdb, ~800 periodic terms) costs more than the Chebyshev evaluation itself, so callers
  // evaluating several bodies at one instant can convert once.
  Vec6d state(Body target, Body center, double jd1_tdb, double jd2_tdb) const;

  // Header constant by name ("AU", "EMRAT", "GM1", ...); throws InputError if absent.
  double constant(std::string_view name) const;
  bool has_constant(std::string_view name) const;
  const std::vector<std::pair<std::string, double>>& constants() const { return constants_; }

  Epoch start() const;  // first loaded instant (TDB)
  Epoch end() const;    // last loaded instant (TDB)
  int de_number() const { return de_number_; }
  const std::string& title() const { return title_; }
  const std::string& path() const { return path_; }
  double au_km() const { return au_km_; }
  double earth_moon_mass_ratio() const { return emrat_; }
  double record_span_days() const { return step_days_; }
  int coefficients_per_record() const { return ncoeff_; }

 private:
  // One Chebyshev item of the pointer table: 1-based offset into a record, coefficients per
  // component, number of sub-intervals per record.
  struct Item {
    int offset = 0;
    int ncoef = 0;
    int nsub = 0;
  };
  static JplEphemeris read_records(const std::string& path, double jd1_first, double jd2_first,
                                   double jd1_last, double jd2_last);
  // State of DE item (0 = Mercury … 10 = Sun, SSB-centred except 9 = geocentric Moon) in km and
  // km/day at TDB Julian date jd1 + jd2.
  void item_state(int item, double jd1, double jd2, double out[6]) const;
  // Barycentric state (km, km/day) of a body.
  void barycentric_state(Body body, double jd1, double jd2, double out[6]) const;
  // Record index for the date, or throws.
  std::size_t record_index(double jd1, double jd2, double* t_in_record_days) const;

  std::string path_;
  std::string title_;
  int de_number_ = 0;
  double au_km_ = 0.0;
  double emrat_ = 0.0;
  double start_jd_ = 0.0;  // first loaded record start, TDB
  double end_jd_ = 0.0;    // last loaded record end, TDB
  double step_days_ = 0.0;
  int ncoeff_ = 0;
  Item items_[13];
  std::vector<std::pair<std::string, double>> constants_;
  std::vector<double> coefficients_;  // records × ncoeff, native byte order
  std::size_t n_records_ = 0;
};

}  // namespace sk
