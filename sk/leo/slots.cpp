#include "sk/leo/slots.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace sk::leo {

const char* to_string(SlotType type) {
  switch (type) {
    case SlotType::out_of_plane: return "out_of_plane";
    case SlotType::in_plane: return "in_plane";
    case SlotType::mixed: return "mixed";
  }
  return "?";
}

std::optional<SlotType> parse_slot_type(std::string_view name) {
  for (SlotType t : {SlotType::out_of_plane, SlotType::in_plane, SlotType::mixed})
    if (name == to_string(t)) return t;
  return std::nullopt;
}

namespace {

std::string degrees(double rad) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g deg", rad / constants::deg);
  return buf;
}

}  // namespace

std::optional<SlotProblem> check_slot(const ManeuverSlot& s) {
  if (!std::isfinite(s.duration)) return SlotProblem{0, -1, "duration", "the duration is not a finite number"};
  if (!(s.duration > 0.0)) return SlotProblem{0, -1, "duration", "the duration must be positive"};
  if (s.duration > max_slot_duration)
    return SlotProblem{0, -1, "duration", "the duration exceeds a day (86400 s): a slot is a window within an orbit"};
  const std::pair<const char*, double> tilts[] = {{"gamma_plus", s.gamma_plus}, {"gamma_minus", s.gamma_minus}};
  for (const auto& [name, g] : tilts) {
    if (!std::isfinite(g)) return SlotProblem{0, -1, name, "the tilt is not a finite number"};
    if (s.type != SlotType::mixed && g != 0.0)
      return SlotProblem{0, -1, name, "only mixed slots have a tilt (gamma_plus, gamma_minus): it must be 0 here"};
    if (g < 0.0 || g > max_mixed_tilt)
      return SlotProblem{0, -1, name, "the tilt " + degrees(g) + " lies outside [0, 45] deg (Cavallari 2019 §5.2 caps it at 45 deg)"};
  }
  return std::nullopt;
}

std::optional<SlotProblem> check_slots(std::span<const ManeuverSlot> slots) {
  std::map<SlotType, std::size_t> last_of_type;
  for (std::size_t k = 0; k < slots.size(); ++k) {
    if (auto p = check_slot(slots[k])) {
      p->index = k;
      return p;
    }
    if (k > 0 && slots[k].start - slots[k - 1].start < 0.0)
      return SlotProblem{k, static_cast<long>(k - 1), "start", "the slot starts before the previous one: slots must be in chronological order"};
    const auto it = last_of_type.find(slots[k].type);
    // 1 µs of tolerance: the resolution of a slot file (back-to-back split slots stay valid).
    if (it != last_of_type.end() && slots[k].start - slots[it->second].end() < -1e-6)
      return SlotProblem{k, static_cast<long>(it->second), "start",
                         std::string("the slot overlaps the previous ") + to_string(slots[k].type) + " slot"};
    last_of_type[slots[k].type] = k;
  }
  return std::nullopt;
}

}  // namespace sk::leo
