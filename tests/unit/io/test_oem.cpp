// CCSDS OEM reader and writer: the NASA/JSC ISS example (values checked against the file text), a
// write/read round trip, and the deliberately malformed CCSDS examples, each rejected with its line.
#include <gtest/gtest.h>

#include <filesystem>

#include "sk/core/error.hpp"
#include "sk/io/oem.hpp"

namespace {

using namespace sk;
const std::string dir = std::string(SK_SHARED_DATA_DIR) + "/ccsds/oem/";

TEST(Oem, ReadsTheIssExample) {
  const io::Oem oem = io::read_oem(dir + "ISS.resampled.truncated.txt");
  ASSERT_EQ(oem.segments.size(), 1u);
  const auto& seg = oem.segments[0];
  EXPECT_EQ(seg.metadata.object_name, "ISS");
  EXPECT_EQ(seg.metadata.object_id, "1998-067-A");
  EXPECT_EQ(seg.metadata.ref_frame, "EME2000");
  EXPECT_EQ(seg.states.size(), 25u);  // 25 data lines in the file
  // First line: 2022-01-17T12:00:00.000 545.284043961596 4217.457419990610 ... -7.63639664838008
  EXPECT_EQ(seg.states[0].epoch, Epoch::parse("2022-01-17T12:00:00.000"));
  EXPECT_DOUBLE_EQ(seg.states[0].state[0], 545284.043961596);
  EXPECT_DOUBLE_EQ(seg.states[0].state[3], -7636.39664838008);
  EXPECT_EQ(seg.metadata.stop_time, Epoch::parse("2022-01-18T12:00:00.000"));
}

TEST(Oem, WriteReadRoundTripKeepsMicrometres) {
  io::Oem oem;
  oem.creation_date = "2026-12-12T00:00:00";
  io::OemSegment seg;
  seg.metadata.object_name = "TEST SAT";
  seg.metadata.object_id = "2003-001A";
  seg.metadata.start_time = Epoch::from_calendar(2003, 1, 1);
  seg.metadata.stop_time = seg.metadata.start_time + 7200.0;
  for (int k = 0; k < 3; ++k) {
    io::OemStateLine s;
    s.epoch = seg.metadata.start_time + 3600.0 * k;
    s.state << 42164137.123456 + k, -1234.5678901, 7.25, 0.001234567, 3074.6601234567, -0.5;
    seg.states.push_back(s);
  }
  io::OemCovariance c;
  c.epoch = seg.metadata.start_time;
  c.covariance = Mat6d::Identity() * 4.0;
  c.covariance(3, 0) = c.covariance(0, 3) = 0.125;
  seg.covariances.push_back(c);
  oem.segments.push_back(seg);
  const std::string path = (std::filesystem::temp_directory_path() / "sk_test_roundtrip.oem").string();
  io::write_oem(path, oem);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const io::Oem back = io::read_oem(path);
  ASSERT_EQ(back.segments.size(), 1u);
  ASSERT_EQ(back.segments[0].states.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const auto& a = seg.states[k];
    const auto& b = back.segments[0].states[k];
    EXPECT_NEAR(b.epoch - a.epoch, 0.0, 1e-6);
    // Written with 9 decimals in km and 12 in km/s: 1 µm and 1 nm/s, plus double rounding.
    EXPECT_LT((b.state.head<3>() - a.state.head<3>()).norm(), 1e-6);
    EXPECT_LT((b.state.tail<3>() - a.state.tail<3>()).norm(), 1e-9);
  }
  EXPECT_LT((back.segments[0].covariances[0].covariance - c.covariance).norm(), 1e-12);
  std::filesystem::remove(path);
}

int failing_line(const std::string& file, std::string* key) {
  try {
    io::read_oem(dir + file);
  } catch (const InputError& e) {
    *key = e.key();
    return e.line();
  }
  return -1;
}

TEST(Oem, RejectsTheMalformedExamplesNamingTheLine) {
  std::string key;
  // Line 44 holds "this-is-not-a-number" in place of the z coordinate.
  EXPECT_EQ(failing_line("OEM-ephemeris-number-format-error.txt", &key), 44);
  EXPECT_EQ(key, "ephemeris data line");
  // Line 33: the second segment says TIME_SYSTEM = TCG, the first UTC.
  EXPECT_EQ(failing_line("OEM-inconsistent-time-systems.txt", &key), 33);
  EXPECT_EQ(key, "TIME_SYSTEM");
  // Line 55: fifth covariance row with 4 instead of 5 values.
  EXPECT_EQ(failing_line("OEM-too-few-covariance-columns.txt", &key), 55);
  EXPECT_EQ(key, "covariance");
}

}  // namespace
