// Reproduction of de Bruijn 2017 Table 2.2, "Maximum mean to osculation variations of the synchronous
// orbital elements over one year for a satellite at 19.2°, over the period 1 March 2010 to
// 1 March 2011": the yearly maxima of |x^o2m| per element from SlotCentreTables, built with the
// simulator's truth force model at the slot centre (embedded 10×10 field, analytic Sun and Moon,
// cannonball SRP with the conical shadow; 3,000 kg, 120 m², C_R = 1.2, de Bruijn 2017 §4).
//
// The thesis evaluates Kamel's analytic theory; here the same Table 2.1 term selection is applied
// to the numerically integrated linearised Gauss equations (see docs/notes/geo.md for what agrees,
// what does not and why).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "sk/core/constants.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/env/gravity.hpp"
#include "sk/geo/slot_centre_tables.hpp"
#include "sk/geo/slot_centre_forces.hpp"
#include "sk/geo/slot_frame.hpp"

namespace sk {
namespace {

constexpr double day = 86400.0;

struct YearSetup {
  Epoch begin = Epoch::from_calendar(2010, 3, 1, 10, 0, 0.0);
  Epoch end = begin + 365.0 * day;
  std::shared_ptr<const EarthRotation> rotation =
      std::make_shared<const EarthRotation>(begin - day, end + day, EarthOrientationSource{});
  geo::SlotFrame frame{rotation, 19.2 * constants::deg};

  // As sk/sim/geo_simulation.cpp make_dynamics builds the truth for the de Bruijn 2017 scenario.
  Dynamics dynamics(bool sun, bool moon) const {
    Dynamics d;
    d.reference_epoch = rotation->reference();
    d.earth_rotation = rotation;
    d.ephemeris = make_low_precision_ephemeris();
    add_forces(d, {.gravity_field = std::make_shared<SphericalHarmonicGravity>(default_gravity_model(), 10, 10),
                   .sun = sun, .moon = moon, .srp = true, .shadow = ShadowModel::Conical});
    d.spacecraft.mass = 3000.0;
    d.spacecraft.srp_area = 120.0;
    d.spacecraft.cr = 1.2;
    return d;
  }
};

void print(const char* label, const Vec6d& m) {
  std::printf("%-22s %8.3f nrad/s %8.4f e-3 %8.4f e-3 %8.4f mrad %8.4f mrad %8.4f mrad\n", label,
              m(0) * 1e9, m(1) * 1e3, m(2) * 1e3, m(3) * 1e3, m(4) * 1e3, m(5) * 1e3);
}

// Largest |x| per element over the year of one part of the map, on a 10-minute grid; `when`
// receives the day of the maximum.
template <class Part>
Vec6d max_abs(const geo::SlotCentreTables& tables, Part part, Vec6d* when = nullptr) {
  Vec6d m = Vec6d::Zero(), at = Vec6d::Zero();
  for (double s = 0.0; s <= 365.0 * day; s += 600.0) {
    const Vec6d x = (tables.*part)(tables.begin() + s).cwiseAbs();
    for (int e = 0; e < 6; ++e)
      if (x(e) > m(e)) m(e) = x(e), at(e) = s / day;
  }
  if (when) *when = at;
  return m;
}

// Diagnostic: the Sun and Moon tidal acceleration truncated at the quadrupole (the P2 term of the
// third-body disturbing function, GM/d³ [3 (ŝ·r) ŝ − r]), which is where first-order analytic
// theories such as Kamel's stop; the difference to the full point-mass acceleration is the
// octupole and higher (a/d = 0.11 for the Moon).
geo::SlotCentreForces with_quadrupole_third_body(geo::SlotCentreForces f, const YearSetup& year,
                                                 std::shared_ptr<const SunMoonEphemeris> eph) {
  const geo::SlotFrame frame = year.frame;
  f.third_body_rtn = [frame, eph](const Epoch& t) {
    const Vec3d r = geo::slot_centre_position_gcrf(frame, t);
    Vec3d a = Vec3d::Zero();
    for (const auto& [body, gm] :
         {std::pair{eph->sun(t), constants::gm_sun}, std::pair{eph->moon(t), constants::gm_moon}}) {
      const double d = body.norm();
      const Vec3d s = body / d;
      a += gm / (d * d * d) * (3.0 * s.dot(r) * s - r);
    }
    return Vec3d(geo::slot_centre_gcrf_to_rtn(frame, t) * a);
  };
  return f;
}

TEST(GeoTable22, YearlyMaximaOfTheOsculatingToMeanMap) {
  const YearSetup year;
  const geo::SlotCentreTables tables(geo::slot_centre_forces(year.dynamics(true, true), year.frame),
                                     year.begin, year.end);
  const Vec6d max = tables.max_abs_osculating_to_mean();

  // Table 2.2 of de Bruijn 2017 (Δn in rad/s, e dimensionless, i and ΔL in rad).
  Vec6d table;
  table << 4.8e-9, 0.12e-3, 0.12e-3, 0.53e-3, 0.49e-3, 0.23e-3;

  print("Table 2.2", table);
  print("this map", max);
  print("  geopotential (T)",
        max_abs(tables, &geo::SlotCentreTables::osculating_to_mean_geopotential));
  Vec6d when;
  print("  Sun + Moon",
        max_abs(tables, &geo::SlotCentreTables::osculating_to_mean_third_body, &when));
  std::printf("  (day of each maximum: %.2f %.2f %.2f %.2f %.2f %.2f)\n", when(0), when(1), when(2),
              when(3), when(4), when(5));
  for (const bool sun : {true, false}) {
    const geo::SlotCentreTables one(geo::slot_centre_forces(year.dynamics(sun, !sun), year.frame),
                                    year.begin, year.end);
    print(sun ? "  Sun only" : "  Moon only",
          max_abs(one, &geo::SlotCentreTables::osculating_to_mean_third_body));
  }
  Vec6d p2_map = Vec6d::Zero();
  {
    const geo::SlotCentreTables quadrupole(
        with_quadrupole_third_body(geo::slot_centre_forces(year.dynamics(true, true), year.frame),
                                   year, make_low_precision_ephemeris()),
        year.begin, year.end);
    print("  Sun + Moon, P2 only",
          max_abs(quadrupole, &geo::SlotCentreTables::osculating_to_mean_third_body));
    p2_map = quadrupole.max_abs_osculating_to_mean();
    print("  this map with P2 only", p2_map);
  }
  {
    // Diagnostic: sensitivity to the lunar/solar theory (Meeus ch. 25/47 instead of M&G).
    Dynamics d = year.dynamics(true, true);
    d.ephemeris = make_meeus_ephemeris();
    const geo::SlotCentreTables meeus(geo::slot_centre_forces(d, year.frame), year.begin, year.end);
    print("  this map, Meeus Sun/Moon", meeus.max_abs_osculating_to_mean());
  }
  // Diagnostic: ΔL̇ = Δn − 2 u_r/(n a) (eq. 2.11); which of the two feeds the ΔL maximum.
  // Hypothesis (issue #20): Kamel's g1 combines the two parts of eq. (2.11) with another sign or
  // weight. The largest ΔL any relative sign can give is the sum of the two parts' maxima.
  double dl_part[2] = {0.0, 0.0};
  for (const int keep : {0, 1}) {
    geo::SlotCentreForces f = geo::slot_centre_forces(year.dynamics(true, true), year.frame);
    const auto full = f.third_body_rtn;
    f.third_body_rtn = [full, keep](const Epoch& t) {
      Vec3d u = full(t);
      u(keep == 0 ? 1 : 0) = 0.0;  // keep u_r only (direct ΔL term) or u_t only (via Δn)
      return u;
    };
    const geo::SlotCentreTables part(f, year.begin, year.end);
    const Vec6d m = max_abs(part, &geo::SlotCentreTables::osculating_to_mean_third_body);
    print(keep == 0 ? "  Sun + Moon, u_r only" : "  Sun + Moon, u_t only", m);
    dl_part[keep] = m(5);
  }
  std::printf("  dL: u_r part %.4f + u_t part %.4f = %.4f mrad at most (table 0.23)\n", dl_part[0] * 1e3,
              dl_part[1] * 1e3, (dl_part[0] + dl_part[1]) * 1e3);

  // What is asserted, element by element (table: 4.8 nrad/s, 0.12e-3, 0.12e-3, 0.53, 0.49, 0.23 mrad;
  // printed to two digits, so ±0.05 nrad/s, ±0.005e-3, ±0.005 mrad of rounding):
  // * i_x, i_y: the Sun's semi-annual and the Moon's fortnightly terms; robust in our model (P2-only
  //   or Meeus change them by < 0.001 mrad). Measured −0.015 / +0.007 mrad. Tolerance: rounding plus
  //   the open i_x difference, ±0.02 mrad.
  // * e_x, e_y: the geopotential daily term (J2 radial, 0.037e-3) plus the luni-solar tides; they
  //   need the full third-body expansion (the quadrupole alone gives 0.095 / 0.087e-3, −21 / −28 %),
  //   so the thesis's e rules out a quadrupole-only Kamel series. Measured −0.0065 / +0.0024e-3.
  //   Tolerance: rounding plus the open e_x difference, ±0.007e-3.
  // * Δn: the half-daily tides. The thesis's 4.8 lies between our quadrupole-only map (4.63) and
  //   the full expansion (5.24; the Moon's octupole, a/d = 0.11, adds 13 %): explained by how much
  //   of the octupole Kamel's lunar series keeps, which the thesis does not say. Asserted: the table
  //   within [P2-only, full] (± rounding), and our full map not more than 10 % above it.
  // * ΔL: 15 % below the table, open (docs/models.md lists the hypotheses tested: fit span 364–366 d
  //   and start, polynomial degree 7–10 and basis, one-month averaging of eq. 2.39, Meeus Sun/Moon,
  //   quadrupole only, another sign of the Δn part — none reaches 0.23). Asserted below the table by at most the measured
  //   0.035 mrad plus rounding, so that a change either way is seen.
  const char* names[6] = {"dn", "ex", "ey", "ix", "iy", "dL"};
  for (int e : {3, 4}) EXPECT_NEAR(max(e), table(e), 0.02e-3) << names[e];
  for (int e : {1, 2}) EXPECT_NEAR(max(e), table(e), 0.007e-3) << names[e];
  const double dn_p2 = p2_map(0);
  EXPECT_LE(dn_p2, table(0) + 0.05e-9);
  EXPECT_GE(max(0), table(0) - 0.05e-9);
  EXPECT_LE(max(0), 1.10 * table(0));
  //   The sign hypothesis is refuted: the two parts of eq. (2.11) (u_r 0.168, u_t via Δn 0.036
  //   mrad) add to at most 0.204 mrad, below the table by more than its rounding.
  EXPECT_LT(dl_part[0] + dl_part[1], table(5) - 0.005e-3);
  EXPECT_LT(max(5), table(5) + 0.005e-3);
  EXPECT_GT(max(5), table(5) - 0.040e-3);
}

}  // namespace
}  // namespace sk
