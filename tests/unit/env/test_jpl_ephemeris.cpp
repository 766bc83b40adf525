// JPL DE reader: header contents against the published DE440/DE405 constants, velocity against
// the numerical derivative of position, continuity across record and sub-interval boundaries,
// the geocentric Sun against ERFA's independent VSOP2000-based eraEpv00, and clear errors for
// bad files and epochs.
#include <erfa.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/env/jpl_ephemeris.hpp"

namespace sk {
namespace {

const std::string de440_path =
    std::string(SK_SHARED_DATA_DIR) + "/ephemerides/linux_p1550p2650.440";
const std::string de405_path = std::string(SK_SHARED_DATA_DIR) + "/ephemerides/unxp0003.405";

const JplEphemeris& de440() {
  static const JplEphemeris e = JplEphemeris::read(de440_path);
  return e;
}
const JplEphemeris& de405() {
  static const JplEphemeris e = JplEphemeris::read(de405_path);
  return e;
}

double tdb_jd(const Epoch& t) {
  const auto [a, b] = t.jd(TimeScale::TDB);
  return a + b;
}

// Published constants: DE440 (Park et al. 2021, AJ 161:105, Table 7): AU = 149597870.700 km,
// EMRAT = 81.3005682214972154, GM_Sun = 0.295912208284119560e-3 au³/d²; DE405 (Standish 1998,
// IOM 312.F-98-048): AU = 149597870.691 km, EMRAT = 81.30056. The file spans are given in
// README-source*.txt beside the files. Both files have 1018 coefficients per record.
TEST(JplEphemeris, De440Header) {
  const JplEphemeris& e = de440();
  EXPECT_EQ(e.de_number(), 440);
  EXPECT_EQ(e.title().rfind("JPL Planetary Ephemeris DE440/LE440", 0), 0u);
  EXPECT_DOUBLE_EQ(e.au_km(), 149597870.700);
  EXPECT_NEAR(e.earth_moon_mass_ratio(), 81.3005682214972154, 1e-13);
  EXPECT_NEAR(e.constant("GMS"), 0.295912208284119560e-3, 1e-19);
  EXPECT_DOUBLE_EQ(e.constant("CLIGHT"), 299792.458);
  EXPECT_EQ(e.coefficients_per_record(), 1018);
  EXPECT_DOUBLE_EQ(e.record_span_days(), 32.0);
  EXPECT_NEAR(tdb_jd(e.start()), 2451504.5, 1e-9);  // 1999-11-22T00:00 TDB
  EXPECT_NEAR(tdb_jd(e.end()), 2451696.5, 1e-9);    // 2000-06-01T00:00 TDB
  EXPECT_THROW(e.constant("NOSUCH"), InputError);
}

// The DE405 test file is big-endian: reading it at all exercises the byte swap.
TEST(JplEphemeris, De405HeaderBigEndian) {
  const JplEphemeris& e = de405();
  EXPECT_EQ(e.de_number(), 405);
  EXPECT_DOUBLE_EQ(e.au_km(), 149597870.691);
  EXPECT_DOUBLE_EQ(e.earth_moon_mass_ratio(), 81.30056);
  EXPECT_EQ(e.coefficients_per_record(), 1018);
  EXPECT_NEAR(tdb_jd(e.start()), 2452624.5, 1e-9);  // 2002-12-16
  EXPECT_NEAR(tdb_jd(e.end()), 2453040.5, 1e-9);    // 2004-02-05
  EXPECT_EQ(e.constants().size(), 156u);
}

// Velocity = d(position)/dt: five-point central difference with h = 600 s. Truncation h⁴ x⁽⁵⁾/30
// ≈ 2e-10 m/s for the geocentric Moon (x⁽⁵⁾ ≈ v n⁴); rounding (18/12)·δp/h, where δp ≈ 10 ulp of
// a 1.5e11 m Chebyshev sum ≈ 3e-4 m, gives ≈ 8e-7 m/s for the heliocentric-scale vectors (h = 60 s
// showed 7–10e-6 m/s, i.e. rounding dominated). Tolerance 2e-6 m/s (≈ 1e-10 of 30 km/s).
TEST(JplEphemeris, VelocityIsTheDerivativeOfPosition) {
  for (const JplEphemeris* e : {&de440(), &de405()}) {
    const double span = e->end() - e->start();
    for (double f : {0.013, 0.31, 0.5, 0.77, 0.96}) {
      const Epoch t = e->start() + f * span;
      for (auto [target, center] : {std::pair{Body::Moon, Body::Earth},
                                    {Body::Sun, Body::Earth},
                                    {Body::Earth, Body::SolarSystemBarycenter},
                                    {Body::Mars, Body::Sun},
                                    {Body::Jupiter, Body::Earth}}) {
        // The file's velocity is d/dTDB; Epoch steps are SI (TT) seconds, and dTDB/dTT − 1
        // reaches 3e-10 (1e-5 m/s at 30 km/s), so the step is measured in TDB.
        const double h = 600.0;
        const auto [a1, a2] = (t - h).jd(TimeScale::TDB);
        const auto [b1, b2] = (t + h).jd(TimeScale::TDB);
        const double h_tdb = 0.5 * ((b1 - a1) + (b2 - a2)) * 86400.0;
        const Vec3d numeric =
            (e->position(target, center, t - 2 * h) - 8.0 * e->position(target, center, t - h) +
             8.0 * e->position(target, center, t + h) - e->position(target, center, t + 2 * h)) /
            (12.0 * h_tdb);
        const Vec3d v = e->state(target, center, t).tail<3>();
        EXPECT_LT((v - numeric).norm(), 2e-6)
            << "DE" << e->de_number() << " " << to_string(target) << " wrt " << to_string(center);
      }
    }
  }
}

// Continuity at every record boundary (32 d) and every lunar sub-interval boundary (4 d): the
// states 1 ms either side, moved to the boundary with the velocity (error a·ε²/2 ≈ 3e-9 m), must
// agree to < 1 mm in position and < 1e-7 m/s in velocity.
TEST(JplEphemeris, ContinuousAcrossRecordAndSubintervalBoundaries) {
  for (const JplEphemeris* e : {&de440(), &de405()}) {
    const double span_days = (e->end() - e->start()) / 86400.0;
    const double eps = 1e-3;
    for (double day = 4.0; day < span_days - 1.0; day += 4.0) {
      const Epoch b = e->start() + day * 86400.0;
      for (auto [target, center] : {std::pair{Body::Moon, Body::Earth},
                                    {Body::Sun, Body::Earth},
                                    {Body::EarthMoonBarycenter, Body::SolarSystemBarycenter}}) {
        const Vec6d before = e->state(target, center, b - eps);
        const Vec6d after = e->state(target, center, b + eps);
        const Vec3d jump =
            (after.head<3>() - after.tail<3>() * eps) - (before.head<3>() + before.tail<3>() * eps);
        EXPECT_LT(jump.norm(), 1e-3)
            << "DE" << e->de_number() << " day " << day << " " << to_string(target);
        // Velocity: the change across the boundary must equal the change over the next 2 ms
        // (a·2ε ≈ 1e-5 m/s either way; their difference is jerk·(2ε)² ≈ 1e-16 m/s if continuous).
        const Vec6d later = e->state(target, center, b + 3 * eps);
        const Vec3d dv_across = after.tail<3>() - before.tail<3>();
        const Vec3d dv_next = later.tail<3>() - after.tail<3>();
        EXPECT_LT((dv_across - dv_next).norm(), 1e-7)
            << "DE" << e->de_number() << " day " << day << " " << to_string(target);
      }
    }
  }
}

// ERFA's eraEpv00 (a VSOP2000 fit; documented vs DE405 over 1900–2100: heliocentric position
// error RMS 3.7 km, max 11.2 km) gives the heliocentric Earth in BCRS axes. The reversed vector is
// the geocentric Sun; it checks our Earth = EMB − Moon/(1 + EMRAT) assembly, units and axes.
TEST(JplEphemeris, GeocentricSunAgreesWithErfaEpv00) {
  for (const JplEphemeris* e : {&de440(), &de405()}) {
    const double span = e->end() - e->start();
    double worst = 0.0;
    for (double dt = 0.0; dt <= span; dt += 86400.0) {
      const Epoch t = e->start() + dt;
      const auto [jd1, jd2] = t.jd(TimeScale::TDB);
      double pvh[2][3];
      double pvb[2][3];
      eraEpv00(jd1, jd2, pvh, pvb);
      const Vec3d sun_erfa = -Vec3d(pvh[0][0], pvh[0][1], pvh[0][2]) * (e->au_km() * 1e3);
      worst = std::max(worst, (e->position(Body::Sun, Body::Earth, t) - sun_erfa).norm());
    }
    EXPECT_LT(worst, 11.2e3 + 0.5e3) << "DE" << e->de_number();  // + DE405↔DE44x Earth change
  }
}

// Physical sanity of the Earth–Moon distance (perigee/apogee extremes 356.4–406.7 thousand km)
// and the Sun (0.9833–1.0167 AU), daily over both files.
TEST(JplEphemeris, DistancesArePhysical) {
  for (const JplEphemeris* e : {&de440(), &de405()}) {
    const double span = e->end() - e->start();
    for (double dt = 0.0; dt <= span; dt += 86400.0) {
      const Epoch t = e->start() + dt;
      const double moon = e->position(Body::Moon, Body::Earth, t).norm();
      const double sun =
          e->position(Body::Sun, Body::Earth, t).norm() / constants::astronomical_unit;
      EXPECT_GT(moon, 356.3e6);
      EXPECT_LT(moon, 406.8e6);
      EXPECT_GT(sun, 0.9832);
      EXPECT_LT(sun, 1.0168);
    }
  }
}

// Relative states compose: Moon–Earth = (Moon–SSB) − (Earth–SSB) to rounding of the 1.5e11 m
// barycentric vectors (~1e-4 m); the Sun-from-Earth special case equals the general difference.
TEST(JplEphemeris, RelativeStatesCompose) {
  const JplEphemeris& e = de440();
  const Epoch t = e.start() + 40.3 * 86400.0;
  const Vec6d direct = e.state(Body::Moon, Body::Earth, t);
  const Vec6d via_ssb = e.state(Body::Moon, Body::SolarSystemBarycenter, t) -
                        e.state(Body::Earth, Body::SolarSystemBarycenter, t);
  EXPECT_LT((direct.head<3>() - via_ssb.head<3>()).norm(), 1e-3);
  const Vec6d sun = e.state(Body::Sun, Body::Earth, t);
  const Vec6d sun_ssb = e.state(Body::Sun, Body::SolarSystemBarycenter, t) -
                        e.state(Body::Earth, Body::SolarSystemBarycenter, t);
  EXPECT_LT((sun.head<3>() - sun_ssb.head<3>()).norm(), 1e-3);
  EXPECT_EQ(e.state(Body::Mars, Body::Mars, t), Vec6d::Zero());
  // The ratio of the Earth and Moon offsets from the EMB is EMRAT by construction of the file.
  const Vec3d earth = e.position(Body::Earth, Body::EarthMoonBarycenter, t);
  const Vec3d moon = e.position(Body::Moon, Body::EarthMoonBarycenter, t);
  EXPECT_NEAR(moon.norm() / earth.norm(), e.earth_moon_mass_ratio(), 1e-9);
}

// Loading a sub-span gives identical numbers for epochs inside it and refuses epochs outside.
TEST(JplEphemeris, PartialReadMatchesFullRead) {
  const Epoch first = de405().start() + 100 * 86400.0;
  const Epoch last = first + 50 * 86400.0;
  const JplEphemeris part = JplEphemeris::read(de405_path, first, last);
  EXPECT_LE(part.start(), first);
  EXPECT_GE(part.end(), last);
  EXPECT_LT(part.end() - part.start(), 100 * 86400.0);
  const Epoch t = first + 20.7 * 86400.0;
  // Not bit-identical: the time within the record is formed from a different first-record JD.
  // Rounding of t (≈ 1e-16 of 32 d) moves the Moon by < 1e-6 m.
  const Vec6d diff =
      part.state(Body::Moon, Body::Earth, t) - de405().state(Body::Moon, Body::Earth, t);
  EXPECT_LT(diff.head<3>().norm(), 1e-6);
  EXPECT_LT(diff.tail<3>().norm(), 1e-9);
  EXPECT_THROW(part.state(Body::Moon, Body::Earth, part.end() + 86400.0), InputError);
}

// ---- Bad input ---------------------------------------------------------------------------------

std::vector<char> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string write_temp(const std::string& name, const std::vector<char>& bytes) {
  const auto dir = std::filesystem::temp_directory_path() / "sk_test_jpl";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// The message names the file and says what is wrong.
void expect_input_error(const std::string& path, const std::string& fragment) {
  try {
    (void)JplEphemeris::read(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& err) {
    EXPECT_EQ(err.file(), path);
    EXPECT_NE(std::string(err.what()).find(fragment), std::string::npos) << err.what();
  }
}

TEST(JplEphemeris, EpochOutsideTheFileIsAnInputError) {
  const JplEphemeris& e = de440();
  try {
    (void)e.position(Body::Moon, Body::Earth, e.end() + 3600.0);
    ADD_FAILURE() << "no error";
  } catch (const InputError& err) {
    EXPECT_EQ(err.file(), de440_path);
    EXPECT_EQ(err.key(), "epoch");
  }
  EXPECT_THROW((void)e.position(Body::Sun, Body::Earth, e.start() - 1.0), InputError);
  EXPECT_NO_THROW((void)e.position(Body::Sun, Body::Earth, e.end()));
  EXPECT_NO_THROW((void)e.position(Body::Sun, Body::Earth, e.start()));
}

TEST(JplEphemeris, MissingFileIsAnInputError) {
  expect_input_error("/nonexistent/de440.bin", "cannot open");
}

TEST(JplEphemeris, TruncatedFileIsAnInputError) {
  std::vector<char> bytes = file_bytes(de440_path);
  bytes.resize(bytes.size() - 8144 - 100);  // one record and a bit less
  expect_input_error(write_temp("truncated_ragged.440", bytes), "truncated");
  bytes.resize(3 * 8144);  // whole records, fewer than the header promises
  expect_input_error(write_temp("truncated_whole.440", bytes), "truncated");
  bytes.resize(1000);
  expect_input_error(write_temp("truncated_header.440", bytes), "too short");
}

TEST(JplEphemeris, CorruptHeaderIsAnInputError) {
  const std::vector<char> good = file_bytes(de440_path);
  std::vector<char> bytes = good;
  std::fill(bytes.begin() + 2840, bytes.begin() + 2844, '\x7f');  // NUMDE
  expect_input_error(write_temp("bad_numde.440", bytes), "DE number");
  bytes = good;
  std::fill(bytes.begin() + 2652, bytes.begin() + 2676, '\xff');  // start/end/step → NaN
  expect_input_error(write_temp("bad_span.440", bytes), "start/end/step");
  bytes = good;
  bytes[2696 + 4] = 99;  // Mercury coefficients per sub-interval > 32 → bad pointer table
  expect_input_error(write_temp("bad_ipt.440", bytes), "pointer table");
  bytes = good;
  bytes[2 * 8144 + 5] ^= 0x10;  // first data record's start JD no longer fits the header
  expect_input_error(write_temp("bad_record.440", bytes), "record");
}

// The SunMoonEphemeris adapter interpolates a 2-day table of TDB − TT instead of calling
// eraDtdb for each epoch; against the exact conversion (Epoch::jd(TDB)) the geocentric Sun (which
// moves 30 km/s, so 1 mm ↔ 33 ns) and Moon must agree to 1 mm everywhere in both files.
TEST(JplEphemeris, SunMoonAdapterMatchesExactTdb) {
  for (const auto& [path, e] : {std::pair{de405_path, &de405()}, {de440_path, &de440()}}) {
    const auto eph = make_jpl_ephemeris(path);
    const double span = e->end() - e->start();
    for (double f = 0.0; f <= 1.0; f += 1.0 / 499.0) {
      const Epoch t = e->start() + f * span;
      EXPECT_LT((eph->sun(t) - e->position(Body::Sun, Body::Earth, t)).norm(), 1e-3);
      EXPECT_LT((eph->moon(t) - e->position(Body::Moon, Body::Earth, t)).norm(), 1e-3);
    }
    EXPECT_NO_THROW(eph->sun(e->end()));
    EXPECT_THROW(eph->sun(e->end() + 86400.0), InputError);
  }
}

}  // namespace
}  // namespace sk
