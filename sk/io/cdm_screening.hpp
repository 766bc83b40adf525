// Screening output: a CCSDS 508.0-B-1 Conjunction Data Message for each close approach found by
// sk/conjunction/screening (both objects' GCRF states at TCA, their 6×6 RTN covariances, the
// relative state in the primary's RTN frame, the screening period and volume), written by the
// project's KVN and XML writers (sk/io/cdm.hpp) and read back by its reader unchanged.
//
// The objects' covariances (an element set's default model, an ephemeris's blocks) are
// sk/conjunction/catalogue.hpp's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sk/conjunction/catalogue.hpp"
#include "sk/conjunction/cdm.hpp"
#include "sk/conjunction/screening.hpp"
#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/orbit/tle.hpp"

namespace sk::io {

using conjunction::default_tle_covariance;
using conjunction::ephemeris_covariance;
using conjunction::EpochCovariance;
using conjunction::ObjectCovariance;

struct ScreeningCdmOptions {
  std::string originator = "stationkeep";
  std::string creation_date;  // CCSDS time text; empty: the screening start (reproducible output)
  std::string message_id;     // empty: "<primary id>-<secondary id>-<TCA>"
  std::optional<double> hard_body_radius_m;  // written as the "HBR = … [m]" comment the reader takes
};

// One CDM (REF_FRAME GCRF, states in km and km/s, covariances in m², m²/s, m²/s²).
conjunction::Cdm screening_cdm(const conjunction::CloseApproach& event, const conjunction::ScreeningObject& primary,
                               const conjunction::ScreeningObject& secondary, const ObjectCovariance& primary_covariance,
                               const ObjectCovariance& secondary_covariance,
                               const conjunction::ScreeningOptions& screening, const ScreeningCdmOptions& options = {});

}  // namespace sk::io
