// Slot files of the LEO AOC (Cavallari 2019 chapter 5; sk/io/slot_file.hpp): a round trip through
// the text, and hostile input, each with the exact message (file, line, field).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/io/slot_file.hpp"

namespace {

using namespace sk;
using sk::leo::ManeuverSlot;
using sk::leo::SlotType;
constexpr double deg = constants::deg;

const char* header = "# start (TAI) duration type gamma_plus gamma_minus\n";
const char* good_line = "2026-03-20T00:00:00.000000  600.0  out_of_plane  0  0\n";

std::string message_of(const std::string& text) {
  try {
    (void)io::parse_slot_file(text, "b1.slots");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SlotFile, RoundTripsThroughTheText) {
  // Back-to-back split slots (a mixed slot cut in two) and a mixed slot over an out-of-plane one:
  // the file keeps start and duration to 1 µs and the tilts to 1e-9°.
  const Epoch t0 = Epoch::from_calendar(2026, 3, 20, 0, 12, 31.25, TimeScale::TAI);
  std::vector<ManeuverSlot> slots;
  slots.push_back({t0, 611.84, SlotType::out_of_plane, 0.0, 0.0});
  slots.push_back({t0, 203.9466667, SlotType::mixed, 12.5 * deg, 45.0 * deg});
  slots.push_back({t0 + 203.9466667, 407.8933333, SlotType::mixed, 0.123456789 * deg, 0.0});
  slots.push_back({t0 + 2900.0, 3000.0, SlotType::in_plane, 0.0, 0.0});
  const std::string text = io::format_slot_file(slots);
  const std::vector<ManeuverSlot> back = io::parse_slot_file(text, "mem");
  ASSERT_EQ(back.size(), slots.size());
  for (std::size_t k = 0; k < slots.size(); ++k) {
    EXPECT_NEAR(back[k].start - slots[k].start, 0.0, 1e-6) << k;
    EXPECT_NEAR(back[k].duration, slots[k].duration, 1e-6) << k;
    EXPECT_EQ(back[k].type, slots[k].type) << k;
    EXPECT_NEAR(back[k].gamma_plus, slots[k].gamma_plus, 1e-9 * deg) << k;
    EXPECT_NEAR(back[k].gamma_minus, slots[k].gamma_minus, 1e-9 * deg) << k;
  }
  // Through a file, atomically written.
  const auto dir = std::filesystem::temp_directory_path() / ("sk_slot_file_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.slots").string();
  io::write_slot_file(path, slots);
  EXPECT_EQ(io::read_slot_file(path).size(), slots.size());
  std::filesystem::remove_all(dir);
}

TEST(SlotFile, ReadsCommentsBlankLinesTabsAndCrlf) {
  const std::string text = std::string(header) + "\n   \n2026-03-20T00:00:00\t600\tmixed\t10\t20   # a comment\r\n";
  const auto s = io::parse_slot_file(text, "mem");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].type, SlotType::mixed);
  EXPECT_DOUBLE_EQ(s[0].gamma_plus, 10.0 * deg);
  EXPECT_DOUBLE_EQ(s[0].gamma_minus, 20.0 * deg);
  EXPECT_DOUBLE_EQ(s[0].duration, 600.0);
}

struct Hostile {
  const char* name;
  std::string text;
  std::string message;
};

TEST(SlotFile, HostileInputNamesFileLineAndField) {
  const std::string h = header, g = good_line;
  const std::vector<Hostile> cases = {
      {"garbage_duration", h + "2026-03-20T00:00:00 abc out_of_plane 0 0\n",
       "b1.slots:2: key 'duration': 'abc' is not a number"},
      {"trailing_garbage", h + "2026-03-20T00:00:00 600s out_of_plane 0 0\n",
       "b1.slots:2: key 'duration': '600s' is not a number"},
      {"hex_float", h + "2026-03-20T00:00:00 0x1p9 out_of_plane 0 0\n",
       "b1.slots:2: key 'duration': '0x1p9' is not a number"},
      {"nan_gamma", h + "2026-03-20T00:00:00 600 mixed NaN 0\n",
       "b1.slots:2: key 'gamma_plus': 'NaN': NaN and infinities are not allowed"},
      {"inf_duration", h + "2026-03-20T00:00:00 -inf out_of_plane 0 0\n",
       "b1.slots:2: key 'duration': '-inf': NaN and infinities are not allowed"},
      {"beyond_double", h + "2026-03-20T00:00:00 1e999 out_of_plane 0 0\n",
       "b1.slots:2: key 'duration': '1e999' is out of the range of a double"},
      {"huge_duration", h + "2026-03-20T00:00:00 1e300 out_of_plane 0 0\n",
       "b1.slots:2: key 'duration': the duration exceeds a day (86400 s): a slot is a window within an orbit"},
      {"zero_duration", h + "2026-03-20T00:00:00 0 out_of_plane 0 0\n",
       "b1.slots:2: key 'duration': the duration must be positive"},
      {"negative_duration", h + "2026-03-20T00:00:00 -5 out_of_plane 0 0\n",
       "b1.slots:2: key 'duration': the duration must be positive"},
      {"gamma_above_cap", h + g + "2026-03-20T01:00:00 600 mixed 0 45.5\n",
       "b1.slots:3: key 'gamma_minus': the tilt 45.5 deg lies outside [0, 45] deg (Cavallari 2019 §5.2 caps it at 45 deg)"},
      {"gamma_negative", h + "2026-03-20T01:00:00 600 mixed -1 0\n",
       "b1.slots:2: key 'gamma_plus': the tilt -1 deg lies outside [0, 45] deg (Cavallari 2019 §5.2 caps it at 45 deg)"},
      {"gamma_on_out_of_plane", h + "2026-03-20T01:00:00 600 out_of_plane 3 0\n",
       "b1.slots:2: key 'gamma_plus': only mixed slots have a tilt (gamma_plus, gamma_minus): it must be 0 here"},
      {"unknown_type", h + "2026-03-20T01:00:00 600 radial 0 0\n",
       "b1.slots:2: key 'type': unknown slot type 'radial' (out_of_plane, in_plane or mixed)"},
      {"too_few_fields", h + "2026-03-20T01:00:00 600 out_of_plane\n",
       "b1.slots:2: key 'line': 3 fields, a slot line has 5: start duration type gamma_plus gamma_minus"},
      {"too_many_fields", h + "2026-03-20T01:00:00 600 out_of_plane 0 0 0\n",
       "b1.slots:2: key 'line': 6 fields, a slot line has 5: start duration type gamma_plus gamma_minus"},
      {"unsorted", h + "2026-03-20T01:00:00 600 out_of_plane 0 0\n2026-03-20T00:00:00 600 mixed 1 1\n",
       "b1.slots:3: key 'start': the slot starts before the previous one: slots must be in chronological order (line 2)"},
      {"overlapping", h + g + "2026-03-20T00:05:00 600 mixed 1 1\n2026-03-20T00:09:59 600 out_of_plane 0 0\n",
       "b1.slots:4: key 'start': the slot overlaps the previous out_of_plane slot (line 2)"},
      {"control_byte", h + "2026-03-20T00:00:00 600\x1b[2J out_of_plane 0 0\n",
       "b1.slots:2: key 'line': control byte in the line: 2026-03-20T00:00:00 600\\x1B[2J out_of_plane 0 0"},
      {"invalid_utf8", h + g + "2026-03-20T01:00:00 600 mixed \xff 0\n",
       "b1.slots:3: key 'line': the file is not valid UTF-8 text"},
      {"long_line", h + g + "# " + std::string(600, 'x') + "\n", "b1.slots:3: key 'line': the line is 602 bytes long, at most 512 are allowed"},
      {"empty", h + "\n# nothing\n", "b1.slots: the slot file holds no slot"},
  };
  for (const Hostile& c : cases) EXPECT_EQ(message_of(c.text), c.message) << c.name;
}

TEST(SlotFile, BadStartNamesTheField) {
  const std::string m = message_of(std::string(header) + "2026-13-45T00:00:00 600 out_of_plane 0 0\n");
  EXPECT_EQ(m.rfind("b1.slots:2: key 'start': ", 0), 0u) << m;
  EXPECT_NE(m.find("2026-13-45"), std::string::npos) << m;
}

TEST(SlotFile, RefusesAHugeFileAndADirectory) {
  const auto dir = std::filesystem::temp_directory_path() / ("sk_slot_huge_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "huge.slots").string();
  { std::ofstream(path) << good_line; }
  std::filesystem::resize_file(path, io::max_slot_file_bytes + 1);  // sparse: no 64 MiB written
  try {
    (void)io::read_slot_file(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("64 MiB"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)io::read_slot_file(dir.string()), InputError);
  std::filesystem::remove_all(dir);
}

TEST(SlotFile, RefusesToWriteInvalidSlots) {
  const Epoch t0 = Epoch::from_calendar(2026, 3, 20, 0, 0, 0.0, TimeScale::TAI);
  const std::vector<ManeuverSlot> bad = {{t0, 600.0, SlotType::out_of_plane, 0.0, 0.0},
                                         {t0 + 300.0, 600.0, SlotType::out_of_plane, 0.0, 0.0}};
  try {
    (void)io::format_slot_file(bad);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "slot 2: key 'start': the slot overlaps the previous out_of_plane slot");
  }
}

}  // namespace
