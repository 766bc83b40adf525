// Reading the objects of a screening catalogue (sk/conjunction/catalogue.hpp) from files: TLE files,
// OMMs (KVN or XML; CCSDS 502.0-B-2), OEMs (CCSDS 502.0-B-2, one object per segment, covariance
// blocks kept), or a `stationkeep run` results directory (its ephemeris.oem). Used by
// `stationkeep conjunction screen` and by the [conjunctions] section of a scenario.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sk/conjunction/catalogue.hpp"
#include "sk/conjunction/trajectory.hpp"
#include "sk/core/epoch.hpp"
#include "sk/orbit/tle.hpp"

namespace sk::io {

// The span the objects must cover, and the TEME → GCRF rotation their element sets share.
struct CatalogueSpan {
  Epoch start, end;
  std::shared_ptr<const conjunction::TemeToGcrf> rotation;
  // An ephemeris that does not cover the span is refused; false: kept, to be screened where it is
  // defined (the run's pipeline, whose span is the whole year and more).
  bool require_coverage = true;
};

// All objects of one file. With a span, each element set gets its SGP4 trajectory over it and an
// ephemeris segment that does not cover it is refused (unless
// require_coverage is false) (InputError naming the file, the segment and
// both spans); without one, element sets come without a trajectory (for counting, or to find a
// primary's own span) and ephemerides are not checked. Throws InputError for an empty, unreadable or
// malformed file (the readers' messages name file and line) and for a file with no object.
std::vector<conjunction::CatalogueObject> read_catalogue_file(const std::string& path,
                                                              const std::optional<CatalogueSpan>& span);

// The one element set of a TLE file (omm = false) or a CCSDS OMM file (KVN or XML) that a
// propagation starts from: the file's only set, or, with catalogue_number ≥ 0, the set of that object.
// `choice` is how the caller's user picks a set (e.g. "--tle-object"), for the message. Throws
// InputError naming the file when it holds several sets and none is chosen, or not the chosen one.
TleElements read_element_set(const std::string& path, bool omm, int catalogue_number, std::string_view choice);

}  // namespace sk::io
