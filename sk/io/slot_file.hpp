// Slot files of the LEO autonomous orbit control (Cavallari 2019 §1.4 and chapter 5; the slots are
// in sk/leo/slots.hpp): the windows, computed on the ground, in which the on-board AOC may place a
// manoeuvre of a type, with γ+ and γ− for mixed slots. CNES's format is not published; this one is
// plain text, one slot a line, '#' starting a comment, fields separated by blanks:
//
//     # start (TAI)               duration_s   type          gamma_plus_deg  gamma_minus_deg
//     2026-03-20T00:12:31.250000  611.840000   out_of_plane  0               0
//     2026-03-20T00:12:31.250000  203.946667   mixed         12.5            45
//
// start: ISO 8601 in TAI (the thesis' time scale); duration in seconds, in (0, 86400]; type one of
// out_of_plane, in_plane, mixed; the tilts in degrees, in [0, 45], 0 for non-mixed slots. Slots
// are in chronological order of start and slots of one type do not overlap.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sk/leo/slots.hpp"

namespace sk::io {

inline constexpr std::size_t max_slot_file_bytes = std::size_t{64} << 20;  // a year of slots: ~1.5 MB
inline constexpr std::size_t max_slot_line_bytes = 512;

// Throws InputError naming the file, the line and the field ("start", "duration", "type",
// "gamma_plus", "gamma_minus", or "line" for the line as a whole) for anything but the format
// above: garbage, NaN or infinities, numbers out of range, too many or too few fields, invalid
// UTF-8 or control bytes, unsorted or overlapping slots, and for a file without any slot.
std::vector<leo::ManeuverSlot> parse_slot_file(const std::string& text, const std::string& source);
std::vector<leo::ManeuverSlot> read_slot_file(const std::string& path);

// The file text of valid slots (times to 1 µs, durations to 1 µs, tilts to 1e-9°); InputError
// naming the slot for invalid ones. write_slot_file writes it atomically.
std::string format_slot_file(const std::vector<leo::ManeuverSlot>& slots);
void write_slot_file(const std::string& path, const std::vector<leo::ManeuverSlot>& slots);

}  // namespace sk::io
