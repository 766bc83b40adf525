// Reproduction of Vallado, Fundamentals of Astrodynamics and Applications (4th ed., 2013),
// Example 3-15 and Table 3-6: one state at 2004-04-06 07:51:28.386009 UTC reduced from ITRF to every
// intermediate frame by the IAU-76/FK5 and the IAU-2006/2000 CIO chains. Published values as
// printed in Table 3-6 (also used by AIAA 2006-6753 Appendix C for TEME).
//
// How the published numbers were made matters at the millimetre level. Vallado's programs carry
// the Julian date of UT1 in one double, whose resolution at JD 2453101.8 is 4.7e-10 d = 40 µs; the
// rounding here moves the Earth rotation by ~15 µs, i.e. 8.5 mm on this 7968-km equatorial radius
// (the "6.6 mm in x, −5.5 mm in y, 0 in z" signature of every Earth-rotated result below). The tests
// therefore run twice: with the UT1 of the example rounded the way Vallado's code rounds it (then
// the tables are reproduced to the level of the remaining model differences), and with the exact
// epoch (then the agreement is bounded by that rounding).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sk/core/constants.hpp"
#include "sk/core/frames.hpp"

namespace sk {
namespace {

constexpr double km = 1000.0;
constexpr double as = constants::arcsec;

// Example 3-15 inputs.
const double utc_seconds_of_day = 7 * 3600.0 + 51 * 60.0 + 28.386009;
EopValues vallado_eop(bool with_fk5_offsets) {
  EopValues e;
  e.xp = -0.140682 * as;
  e.yp = 0.333309 * as;
  e.dut1 = -0.4399619;
  e.lod = 0.0015563;
  e.dx = -0.000205 * as;
  e.dy = -0.000136 * as;
  if (with_fk5_offsets) {
    e.dpsi = -0.052195 * as;
    e.deps = -0.003875 * as;
  }
  return e;
}

Vec6d state_km(double x, double y, double z, double vx, double vy, double vz) {
  Vec6d s;
  s << x, y, z, vx, vy, vz;
  return s * km;
}

const Vec6d itrf = state_km(-1033.4793830, 7901.2952754, 6380.3565958, -3.225636520, -2.872451450,
                            5.531924446);

// The exact epoch, and the epoch whose UT1 is Vallado's single-double JD(UT1).
Epoch exact_epoch() {
  return Epoch::from_tai_parts(53101, utc_seconds_of_day + 32.0);
}
Epoch vallado_rounded_epoch() {
  const double jd_ut1 = 2453101.5 + (utc_seconds_of_day - 0.4399619) / 86400.0;
  return Epoch::from_jd(jd_ut1, 0.0, TimeScale::UT1, -0.4399619);
}

struct Expected {
  Frame frame;
  Vec6d state;
  const char* what;
};

void expect_state_near(const Vec6d& got, const Vec6d& want, double pos_tol_m, double vel_tol_mps,
                       const std::string& what) {
  // The agreement figures quoted in docs/notes/timeframes.md come from this line.
  // A reference without a printed velocity has it zero and vel_tol_mps infinite.
  const bool has_velocity = std::isfinite(vel_tol_mps);
  std::printf("  %-32s |dr| = %8.4f mm", what.c_str(), (got.head<3>() - want.head<3>()).norm() * 1e3);
  if (has_velocity) std::printf("  |dv| = %.2e m/s", (got.tail<3>() - want.tail<3>()).norm());
  std::printf("\n");
  if (!has_velocity) {
    EXPECT_LT((got.head<3>() - want.head<3>()).norm(), pos_tol_m) << what;
    return;
  }
  EXPECT_LT((got.head<3>() - want.head<3>()).norm(), pos_tol_m)
      << what << ": position differs by " << (got.head<3>() - want.head<3>()).transpose() << " m";
  EXPECT_LT((got.tail<3>() - want.tail<3>()).norm(), vel_tol_mps)
      << what << ": velocity differs by " << (got.tail<3>() - want.tail<3>()).transpose() << " m/s";
}

// Table 3-6, IAU-76/FK5 column, with the EOP corrections dψ, dε (Vallado's "GCRF" row is the FK5
// chain with the IERS pole offsets, which are referred to the GCRS).
const Expected fk5_with_offsets[] = {
    {Frame::TIRF, state_km(-1033.4750313, 7901.3055856, 6380.3445327, -3.225632747, -2.872442511, 5.531931288), "PEF"},
    {Frame::TOD, state_km(5094.5162030, 6127.3652784, 6380.3445327, 0, 0, 0), "TOD"},
    {Frame::MOD, state_km(5094.0283745, 6127.8708164, 6380.2485164, 0, 0, 0), "MOD"},
    {Frame::GCRF, state_km(5102.5089579, 6123.0114007, 6378.1369282, 0, 0, 0), "GCRF (FK5 + dpsi, deps)"},
};

// IAU-76/FK5 without the offsets: Vallado's "J2000" row (printed to 0.1 m) and the MOD/TOD values
// without corrections that go with it.
const Expected fk5_without_offsets[] = {
    {Frame::TOD, state_km(5094.5147804, 6127.3664612, 6380.3445327, 0, 0, 0), "TOD (no dpsi, deps)"},
    {Frame::MOD, state_km(5094.0290167, 6127.8709363, 6380.2478885, 0, 0, 0), "MOD (no dpsi, deps)"},
};

// Table 3-6, IAU-2006/2000 CIO column.
const Expected cio[] = {
    {Frame::TIRF, state_km(-1033.47503120, 7901.30558560, 6380.34453270, -3.2256327470, -2.8724425110, 5.5319312880), "TIRS"},
    {Frame::CIRF, state_km(5100.01840470, 6122.78636480, 6380.34453270, -4.7453803300, 0.7903414530, 5.5319312880), "CIRS"},
    {Frame::GCRF, state_km(5102.50895290, 6123.01139910, 6378.13693380, -4.7432201610, 0.7905364950, 5.5337557240), "GCRS"},
};

// TEME (Table 3-6 and AIAA 2006-6753 Appendix C): the SGP4 frame from ITRF by polar motion and GMST82.
const Vec6d teme = state_km(5094.18016210, 6127.64465950, 6380.34453270, -4.746131487, 0.785818041,
                            5.531931288);

// Tolerances with Vallado's rounded UT1:
//  FK5: 0.1 mm — the published figures carry 0.05 mm of print rounding; the theories are the same
//  (IAU 1976/1980 as in ERFA), so what remains is constants and rounding inside his code.
//  CIO: 1.5 mm — Table 3-6 was computed with the IAU 2000A X, Y, s series; ERFA's IAU 2006/2000A
//  X, Y, s (eraXys06a, the model this library uses) differs here by 0.9 mm (checked by evaluating
//  both through ERFA).
//  Velocities: 2e-6 m/s — printed to 1e-9 km/s (5e-7 m/s) plus the LOD term of the rotation rate.
constexpr double fk5_tol_m = 1e-4;
constexpr double cio_tol_m = 1.5e-3;
constexpr double vel_tol_mps = 2e-6;
// With the exact epoch, the rounding of Vallado's JD(UT1) enters: ≤ 20 µs of Earth rotation,
// 1.46e-9 rad, i.e. 11.6 mm on the 7968-km equatorial radius and 1.1e-5 m/s on the 7.6-km/s
// velocity.
constexpr double rounding_tol_m = 11.6e-3 + cio_tol_m;
constexpr double rounding_vel_tol_mps = 1.1e-5 + vel_tol_mps;

TEST(ValidationVallado2013Table3_6, Fk5ChainWithPoleOffsets) {
  const Epoch t = vallado_rounded_epoch();
  for (const Expected& e : fk5_with_offsets) {
    const Vec6d got = transform_state(itrf, Frame::ITRF, e.frame, t, vallado_eop(true),
                                      EarthModel::IAU1976_FK5);
    const double vel_tol = e.state.tail<3>().isZero() ? HUGE_VAL : vel_tol_mps;
    expect_state_near(got, e.state, fk5_tol_m, vel_tol, e.what);
  }
}

TEST(ValidationVallado2013Table3_6, Fk5ChainWithoutPoleOffsets) {
  const Epoch t = vallado_rounded_epoch();
  for (const Expected& e : fk5_without_offsets) {
    const Vec6d got = transform_state(itrf, Frame::ITRF, e.frame, t, vallado_eop(false),
                                      EarthModel::IAU1976_FK5);
    expect_state_near(got, e.state, fk5_tol_m, HUGE_VAL, e.what);
  }
  // J2000 row, printed as 5102.5096, 6123.01152, 6378.1363 km and (−4.7432196, 0.7905366,
  // 5.53375619) km/s: tolerance is half the last printed digit (0.05 m; 5e-5 m/s).
  const Vec6d got = transform_state(itrf, Frame::ITRF, Frame::EME2000, t, vallado_eop(false),
                                    EarthModel::IAU1976_FK5);
  EXPECT_NEAR(got[0], 5102.5096 * km, 0.05);
  EXPECT_NEAR(got[1], 6123.01152 * km, 0.005);
  EXPECT_NEAR(got[2], 6378.1363 * km, 0.05);
  EXPECT_NEAR(got[3], -4.7432196 * km, 5e-5);
  EXPECT_NEAR(got[4], 0.7905366 * km, 5e-5);
  EXPECT_NEAR(got[5], 5.53375619 * km, 5e-6);
}

TEST(ValidationVallado2013Table3_6, CioChain) {
  const Epoch t = vallado_rounded_epoch();
  for (const Expected& e : cio) {
    const Vec6d got = transform_state(itrf, Frame::ITRF, e.frame, t, vallado_eop(false),
                                      EarthModel::IAU2006_CIO);
    expect_state_near(got, e.state, cio_tol_m, vel_tol_mps, e.what);
  }
}

TEST(ValidationVallado2013Table3_6, TemeBothChains) {
  const Epoch t = vallado_rounded_epoch();
  for (EarthModel m : {EarthModel::IAU2006_CIO, EarthModel::IAU1976_FK5}) {
    const Vec6d got = transform_state(itrf, Frame::ITRF, Frame::TEME, t, vallado_eop(true), m);
    expect_state_near(got, teme, fk5_tol_m, vel_tol_mps, std::string("TEME ") + std::string(to_string(m)));
  }
}

TEST(ValidationVallado2013Table3_6, ExactEpochWithinUt1RoundingOfTheTable) {
  const Epoch t = exact_epoch();
  for (const Expected& e : cio) {
    const Vec6d got = transform_state(itrf, Frame::ITRF, e.frame, t, vallado_eop(false),
                                      EarthModel::IAU2006_CIO);
    expect_state_near(got, e.state, rounding_tol_m, rounding_vel_tol_mps,
                      std::string("exact ") + e.what);
  }
  for (const Expected& e : fk5_with_offsets) {
    const Vec6d got = transform_state(itrf, Frame::ITRF, e.frame, t, vallado_eop(true),
                                      EarthModel::IAU1976_FK5);
    expect_state_near(got, e.state, rounding_tol_m, HUGE_VAL, std::string("exact ") + e.what);
  }
  const Vec6d got = transform_state(itrf, Frame::ITRF, Frame::TEME, t, vallado_eop(false));
  expect_state_near(got, teme, rounding_tol_m, rounding_vel_tol_mps, "exact TEME");
}

// And back: GCRF (Table 3-6, CIO) → ITRF recovers the example's ITRF state.
TEST(ValidationVallado2013Table3_6, GcrfToItrfRecoversTheExampleState) {
  const Epoch t = vallado_rounded_epoch();
  const Vec6d got = transform_state(cio[2].state, Frame::GCRF, Frame::ITRF, t, vallado_eop(false));
  expect_state_near(got, itrf, cio_tol_m, vel_tol_mps, "GCRF -> ITRF");
}

}  // namespace
}  // namespace sk
