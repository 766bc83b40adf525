// The objects a primary is screened against (sk/conjunction/screening), with what is known of their
// uncertainty: an element set (TLE or GP OMM, no covariance of its own) or an ephemeris (an OEM
// segment, with or without covariance blocks). Used by `stationkeep conjunction screen` and by the
// conjunction pipeline of `stationkeep run` (sk/sim), so both give every object the same covariance.
//
// Default covariance of an element set: diagonal in RTN, an epoch uncertainty by regime and an
// in-track growth linear in |t − element epoch|:
//   perigee below 2,000 km: σ_R = 100 m, σ_T = 500 m + 1,000 m/day·|Δt|, σ_N = 200 m;
//   otherwise (MEO, GEO):   σ_R = 1,000 m, σ_T = 5,000 m + 1,000 m/day·|Δt|, σ_N = 1,000 m;
//   velocity σ along each axis = the position σ of the same axis times the mean motion.
// These values are this project's choice, of the order of the TLE errors that Flohrer, Krag and
// Klinkrad 2008 ("Assessment and categorization of TLE orbit errors for the US SSN catalogue",
// AMOS) report for LEO (a few hundred metres at epoch, most in-track, growing by about a kilometre
// a day); they are not Flohrer's look-up tables, and a CDM built on them says so
// (COVARIANCE_METHOD = DEFAULT and a comment). docs/models.md records the model.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sk/conjunction/screening.hpp"
#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/orbit/tle.hpp"

namespace sk::conjunction {

struct ObjectCovariance {
  Mat6d rtn = Mat6d::Zero();   // SI: m², m²/s, m²/s², in the object's own R, T, N axes at TCA
  std::string method;          // CDM COVARIANCE_METHOD: CALCULATED or DEFAULT
  std::string comment;         // where it came from, written as a COMMENT of the object
};

// The default model above for an element set at t.
ObjectCovariance default_tle_covariance(const TleElements& elements, const Epoch& t);

// A covariance from an ephemeris (an OEM's covariance blocks, SI, each in `frames[k]`: an inertial
// frame name such as GCRF/EME2000, or RTN/RSW/RIC for the object's local frame): the block nearest
// in time to t (no propagation of the covariance; the comment gives its epoch), rotated to the
// object's RTN frame at t with its state there. nullopt when there is none.
struct EpochCovariance {
  Epoch epoch;
  std::string frame;
  Mat6d covariance = Mat6d::Zero();
};
std::optional<ObjectCovariance> ephemeris_covariance(const std::vector<EpochCovariance>& blocks, const Epoch& t,
                                                     const Vec6d& state_gcrf);

struct CatalogueObject {
  ScreeningObject object;
  std::optional<TleElements> elements;     // element sets: the default covariance
  std::vector<EpochCovariance> covariances;  // ephemerides
  std::string source;                      // the file it came from
  // The covariance at t (state: the object's GCRF state there): the element-set model, the
  // ephemeris's nearest block, or — an ephemeris without covariance — zeros, said in the comment.
  ObjectCovariance covariance(const Epoch& t, const Vec6d& state_gcrf) const;
};

}  // namespace sk::conjunction
