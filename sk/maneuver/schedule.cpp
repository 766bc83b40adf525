#include "sk/maneuver/schedule.hpp"

#include "sk/core/error.hpp"

namespace sk::maneuver {

std::string_view to_string(DayActivity activity) {
  switch (activity) {
    case DayActivity::none: return "-";
    case DayActivity::orbit_determination: return "OD";
    case DayActivity::north_south: return "NS";
    case DayActivity::east_west: return "EW";
    case DayActivity::any_burn: return "BURN";
  }
  return "?";
}

DayActivity parse_day_activity(std::string_view text) {
  for (DayActivity a : {DayActivity::none, DayActivity::orbit_determination,
                        DayActivity::north_south, DayActivity::east_west, DayActivity::any_burn}) {
    if (text == to_string(a)) return a;
  }
  throw InputError("unknown schedule day '" + std::string(text) +
                   "' (expected one of \"-\", \"OD\", \"NS\", \"EW\", \"BURN\")");
}

DayActivity OperationsSchedule::activity(long day_index) const {
  if (days.empty()) throw InputError("operations schedule has no days");
  const long n = static_cast<long>(days.size());
  long k = day_index % n;
  if (k < 0) k += n;
  return days[static_cast<std::size_t>(k)];
}

std::vector<long> OperationsSchedule::run_days_with(DayActivity a, long run_days) const {
  std::vector<long> out;
  for (long d = 0; d < run_days; ++d)
    if (activity(d) == a) out.push_back(d);
  return out;
}

std::vector<int> OperationsSchedule::days_with(DayActivity a) const {
  std::vector<int> out;
  for (std::size_t k = 0; k < days.size(); ++k) {
    if (days[k] == a) out.push_back(static_cast<int>(k));
  }
  return out;
}

OperationsSchedule fortnightly_schedule() {
  using enum DayActivity;
  return {{orbit_determination, north_south, orbit_determination, east_west, none, none, none,
           none, none, orbit_determination, east_west, none, none, none}};
}

}  // namespace sk::maneuver
