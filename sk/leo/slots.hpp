// Manoeuvre slots of the CNES autonomous orbit control (Cavallari 2019 §1.4, chapter 5): the time
// windows, computed on the ground and uploaded as slot files, in which the on-board AOC may place a
// manoeuvre of a given type. They encode the eclipse, glare and mission-priority constraints. A
// mixed slot (Cavallari 2019 §5.1) also carries γ+ and γ−, the largest tilt of the thrust from +N
// (for ΔV_N > 0) and from −N (for ΔV_N < 0) toward +T that the glare cone allows. The file format
// is in sk/io/slot_file.hpp.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "sk/core/constants.hpp"
#include "sk/core/epoch.hpp"

namespace sk::leo {

enum class SlotType { out_of_plane, in_plane, mixed };
const char* to_string(SlotType type);
// "out_of_plane", "in_plane", "mixed"; empty for anything else.
std::optional<SlotType> parse_slot_type(std::string_view name);

// A slot never lasts longer than this (project choice: slots are windows within an orbit, and
// CNES's files hold about two per orbit, Cavallari 2019 Table 5.1: 11750 a year at 470 km).
inline constexpr double max_slot_duration = 86400.0;
// γ± never exceed γ_max, which is capped at 45° (Cavallari 2019 §5.2).
inline constexpr double max_mixed_tilt = 45.0 * constants::deg;

struct ManeuverSlot {
  Epoch start;
  double duration = 0.0;  // s, in (0, max_slot_duration]
  SlotType type = SlotType::out_of_plane;
  double gamma_plus = 0.0, gamma_minus = 0.0;  // rad in [0, max_mixed_tilt]; 0 for non-mixed slots
  Epoch end() const { return start + duration; }
};

// Empty when the slots are valid: every duration in (0, max_slot_duration], every γ± finite in
// [0, max_mixed_tilt] (and 0 unless mixed), starts in chronological order, and no two slots of one
// type overlapping by more than 1 µs (slots of different types may: mixed slots are derived from
// out-of-plane ones).
// Otherwise the index of the first offending slot and the reason; `other` is the slot it clashes
// with (unsorted, overlapping), or −1.
struct SlotProblem {
  std::size_t index = 0;
  long other = -1;
  std::string field;  // "start", "duration", "type", "gamma_plus", "gamma_minus"
  std::string message;
};
std::optional<SlotProblem> check_slot(const ManeuverSlot& slot);
std::optional<SlotProblem> check_slots(std::span<const ManeuverSlot> slots);

}  // namespace sk::leo
