// Hostile inputs for the CSSI space-weather reader (issue #16): garbage, truncated records, NaN and
// out-of-range fields, gaps and repeated days, unterminated sections, an oversized file, and epochs
// outside the file. Each case asserts the whole message: file, line, field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sk/core/error.hpp"
#include "sk/env/space_weather.hpp"

namespace sk {
namespace {

namespace fs = std::filesystem;

// Four real records of the snapshot (2020-02-19 to 2020-02-22).
const std::string header = "DATATYPE CssiSpaceWeather\nVERSION 1.2\n# comment\nNUM_OBSERVED_POINTS 4\nBEGIN OBSERVED\n";
const std::string r19 = "2020 02 19 2544 17 20 50 40 40 20 10 10 20 210   7  48  27  27   7   4   4  22  18 1.0 5   0  71.0 0  71.4  71.5  71.7  73.0  73.5\n";
const std::string r20 = "2020 02 20 2544 18 20 30 20 10 20 10 20 30 160   7  15   7   4   7   4   7  18   9 0.9 4   0  71.0 0  71.4  71.5  71.6  72.9  73.5\n";
const std::string r21 = "2020 02 21 2544 19 40 30 30 30 20 30 20 30 230  27  15  15  15   7  15   7   5  13 0.4 2   0  71.0 0  71.4  71.5  72.6  72.7  73.5\n";
const std::string r22 = "2020 02 22 2544 20 30 30 22 22 22 22 22 22 192  15  15   8   8   8   8   8   8  10 0.5 2   2  71.0 0  71.3  71.5  72.6  72.7  73.5\n";
const std::string footer = "END OBSERVED\n";

std::string parse_error(const std::string& text) {
  try {
    (void)SpaceWeatherTable::parse(text, "sw.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(HostileSpaceWeather, AcceptsTheFourRecordBaseline) {
  const SpaceWeatherTable t = SpaceWeatherTable::parse(header + r19 + r20 + r21 + r22 + footer, "sw.txt");
  EXPECT_EQ(t.days().size(), 4u);
  EXPECT_NO_THROW((void)t.nrlmsise00_inputs(Epoch::from_calendar(2020, 2, 22, 6, 0)));
}

TEST(HostileSpaceWeather, RefusesGarbageAndWrongFiles) {
  EXPECT_EQ(parse_error(""), "sw.txt: empty file: not a CSSI space weather file");
  EXPECT_EQ(parse_error("\x7f" "ELF\x01\x02\xff\xfe"), "sw.txt: not a text file (invalid UTF-8 at byte 6)");
  EXPECT_EQ(parse_error("hello world\n"),
            "sw.txt:1: key 'DATATYPE': not a CSSI space weather file (the first line that is not a comment must "
            "be 'DATATYPE CssiSpaceWeather', found 'hello world')");
  EXPECT_EQ(parse_error(header + r19 + footer),
            "sw.txt: key 'OBSERVED': holds 1 daily records; NRLMSISE-00 needs at least 4 (the previous day's flux "
            "and 57 h of ap)");
}

TEST(HostileSpaceWeather, RefusesTruncatedRecordsAndSections) {
  EXPECT_EQ(parse_error(header + r19 + r20.substr(0, 70) + "\n" + r21 + r22 + footer),
            "sw.txt:7: truncated record: 70 characters, a daily record has 130");
  EXPECT_EQ(parse_error(header + r19 + r20 + r21 + r22),
            "sw.txt:9: key 'OBSERVED': the file ends inside section OBSERVED (truncated?)");
  EXPECT_EQ(parse_error(header + r19 + r20 + r21 + r22 + "END DAILY_PREDICTED\n"),
            "sw.txt:10: key 'DAILY_PREDICTED': END without a matching BEGIN");
}

TEST(HostileSpaceWeather, RefusesNanNonNumericAndOutOfRangeFields) {
  std::string nan = r20;
  nan.replace(112, 6, "   nan");
  EXPECT_EQ(parse_error(header + r19 + nan + r21 + r22 + footer),
            "sw.txt:7: key 'F10.7 (observed)': 'nan' is not finite");
  std::string inf = r20;
  inf.replace(118, 6, "   inf");
  EXPECT_EQ(parse_error(header + r19 + inf + r21 + r22 + footer),
            "sw.txt:7: key 'Ctr81 (observed)': 'inf' is not finite");
  std::string word = r20;
  word.replace(46, 4, "  x7");
  EXPECT_EQ(parse_error(header + r19 + word + r21 + r22 + footer),
            "sw.txt:7: key 'ap 00-03 h': 'x7' is not an integer");
  std::string big = r20;
  big.replace(78, 4, " 999");
  EXPECT_EQ(parse_error(header + r19 + big + r21 + r22 + footer),
            "sw.txt:7: key 'Ap (daily)': 999 is outside [0, 400]");
  std::string negative = r20;
  negative.replace(92, 6, "  -5.0");
  EXPECT_EQ(parse_error(header + r19 + negative + r21 + r22 + footer),
            "sw.txt:7: key 'F10.7 (adjusted)': -5.0 is outside [0.001, 1000]");
  std::string blank = r20;
  blank.replace(112, 6, "      ");
  EXPECT_EQ(parse_error(header + r19 + blank + r21 + r22 + footer), "sw.txt:7: key 'F10.7 (observed)': is blank");
  std::string feb30 = r20;
  feb30.replace(7, 3, " 30");
  EXPECT_EQ(parse_error(header + r19 + feb30 + r21 + r22 + footer), "sw.txt:7: key 'day': 30 is outside [1, 29]");
}

TEST(HostileSpaceWeather, RefusesRepeatedDaysAndGaps) {
  EXPECT_EQ(parse_error(header + r19 + r20 + r21 + r21 + r22 + footer),
            "sw.txt:9: key 'date': 2020-02-21 does not follow 2020-02-21 (line 8): days must follow each other");
  EXPECT_EQ(parse_error(header + r19 + r21 + r22 + footer),
            "sw.txt:7: key 'date': 2020-02-21 leaves a gap after 2020-02-19 (line 6): days must follow each other");
  // The "reduced" excerpt that Orekit ships as a parser test repeats 2020-02-21 (its line 22).
  const std::string reduced = std::string(SK_SHARED_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2_reduced.txt";
  try {
    (void)SpaceWeatherTable::read(reduced);
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              reduced + ":23: key 'date': 2020-02-21 does not follow 2020-02-21 (line 22): days must follow each other");
  }
}

TEST(HostileSpaceWeather, RefusesHugeFilesAndDevices) {
  const fs::path dir = fs::temp_directory_path() / ("sk-hostile-sw-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path huge = dir / "huge.txt";
  { std::ofstream(huge) << header; }
  fs::resize_file(huge, max_space_weather_bytes + 1);  // sparse: costs no disk
  try {
    (void)SpaceWeatherTable::read(huge.string());
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the 64 MiB accepted for a space weather file"), std::string::npos) << e.what();
  }
  try {
    (void)SpaceWeatherTable::read("/dev/zero");
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a regular file"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(HostileSpaceWeather, RefusesEpochsOutsideTheFile) {
  const SpaceWeatherTable t = SpaceWeatherTable::parse(header + r19 + r20 + r21 + r22 + footer, "sw.txt");
  const std::string expected_tail =
      " UTC: NRLMSISE-00 inputs are defined from 2020-02-22T00:00:00 to 2020-02-22 24:00 UTC (the file's days "
      "2020-02-19 to 2020-02-22, less the 3 days of ap history and previous-day flux)";
  try {
    (void)t.nrlmsise00_inputs(Epoch::from_calendar(2020, 2, 21, 23, 0));
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "sw.txt: no space weather for 2020-02-21T23:00:00" + expected_tail);
  }
  try {
    (void)t.nrlmsise00_inputs(Epoch::from_calendar(2030, 1, 1));
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "sw.txt: no space weather for 2030-01-01T00:00:00" + expected_tail);
  }
}

}  // namespace
}  // namespace sk
