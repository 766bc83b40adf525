// Reader of GEO station-keeping scenario files (TOML, examples/geo-default.toml documents every
// key). Strict: unknown keys, wrong types, impossible values and missing required keys raise
// sk::InputError naming file, line and key. Units are part of the key names (longitude_deg, ...).
#pragma once

#include <string>
#include <string_view>

#include "sk/sim/geo_scenario.hpp"

namespace sk::io {

// Parses scenario text; `source_name` is used in error messages.
sim::GeoScenario parse_geo_scenario(std::string_view text, const std::string& source_name);
// Reads and parses a file; throws InputError when it cannot be read.
sim::GeoScenario read_geo_scenario(const std::string& path);

// The embedded default scenario (identical to examples/geo-default.toml): slot 19.2°E,
// 2010-03-01T10:00:00 UTC, 364 days, seed-002 Tables 4.3/4.4, conventional planner, Fig. 4.3.
std::string_view default_geo_scenario_text();
sim::GeoScenario default_geo_scenario();

}  // namespace sk::io
