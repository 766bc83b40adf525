// CCSDS Orbit Ephemeris Message, KVN form (CCSDS 502.0-B-2, ch. 5): header, one or more segments of
// META block, ephemeris data lines (epoch, position km, velocity km/s, optional acceleration km/s²)
// and optional covariance blocks (lower triangle, km² … km²/s²). Reader and writer; SI inside.
// The reader rejects malformed input with sk::InputError naming the file, line and keyword.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"

namespace sk::io {

struct OemMetadata {
  std::string object_name;
  std::string object_id;
  std::string center_name = "EARTH";
  std::string ref_frame = "GCRF";
  std::string time_system = "UTC";
  Epoch start_time;
  Epoch stop_time;
  std::optional<Epoch> useable_start_time;
  std::optional<Epoch> useable_stop_time;
  std::string interpolation;  // empty when absent
  int interpolation_degree = 0;
  std::vector<std::string> comments;
};

struct OemStateLine {
  Epoch epoch;
  Vec6d state = Vec6d::Zero();  // m, m/s
  std::optional<Vec3d> acceleration;  // m/s²
};

struct OemCovariance {
  Epoch epoch;
  std::string ref_frame;  // empty: the segment's REF_FRAME
  Mat6d covariance = Mat6d::Zero();  // SI: m², m²/s, m²/s²
};

struct OemSegment {
  OemMetadata metadata;
  std::vector<std::string> comments;  // comments before the data lines
  std::vector<OemStateLine> states;
  std::vector<OemCovariance> covariances;
};

struct Oem {
  std::string version = "2.0";
  std::string creation_date;  // as written (ISO text)
  std::string originator = "stationkeep";
  std::vector<std::string> comments;
  std::vector<OemSegment> segments;
};

Oem read_oem(const std::string& path);
// Parses text; `source` names the origin in error messages.
Oem parse_oem(const std::string& text, const std::string& source);

std::string format_oem(const Oem& oem);
// Writes through a temporary file in the same directory, renamed into place, so a reader never
// sees a half-written file. Throws sk::Error on I/O failure.
void write_oem(const std::string& path, const Oem& oem);

}  // namespace sk::io
