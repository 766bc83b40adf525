// The CCSDS Conjunction Data Message (CCSDS 508.0-B-1) as read from a file: every keyword kept
// verbatim in its block (so a message writes back unchanged), plus the typed quantities the
// collision-probability methods need. Values are in the message's own units (km, km/s, m², …), as
// the names say; conversion to SI happens in sk/conjunction/assess.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sk/conjunction/encounter.hpp"
#include "sk/core/types.hpp"

namespace sk::conjunction {

struct CdmField {
  std::string keyword;
  std::string value;  // as written, without units
  std::string units;  // as written between [ ] or in units="…", empty when absent
  int line = 0;       // 1-based line in the source file
};

// One CCSDS block (header, relative metadata/data, object metadata, OD parameters, additional
// parameters, state vector, covariance matrix): its comments and keywords in file order.
struct CdmBlock {
  std::vector<std::string> comments;
  std::vector<CdmField> fields;
  const CdmField* find(std::string_view keyword) const;
  std::string value_or(std::string_view keyword, std::string fallback = {}) const;
};

struct CdmObject {
  CdmBlock metadata;
  CdmBlock od_parameters;
  CdmBlock additional_parameters;
  CdmBlock state_vector;
  CdmBlock covariance;
  int line = 0;  // line of its OBJECT keyword

  // Typed copies (file units): position km, velocity km/s; covariance in the CDM's RTN order
  // R, T, N, RDOT, TDOT, NDOT, DRG, SRP, THR with units m**2, m**2/s, … (symmetric, lower triangle
  // as given); covariance_dimension is 6 to 9.
  Vec6d state_km = Vec6d::Zero();
  Eigen::Matrix<double, 9, 9> covariance_rtn = Eigen::Matrix<double, 9, 9>::Zero();
  int covariance_dimension = 6;

  std::string name() const { return metadata.value_or("OBJECT_NAME"); }
  std::string designator() const { return metadata.value_or("OBJECT_DESIGNATOR"); }
  std::string ref_frame() const { return metadata.value_or("REF_FRAME"); }
  std::optional<double> area_pc_m2() const;
};

struct Cdm {
  std::string source;  // file name, for messages
  CdmBlock header;
  CdmBlock relative;  // relative metadata/data, including the relative state vector
  std::array<CdmObject, 2> objects;

  std::string tca_text() const { return relative.value_or("TCA"); }
  double miss_distance_m = 0.0;
  std::optional<double> relative_speed_mps;
  std::optional<Vec3d> relative_position_rtn_m;
  std::optional<Vec3d> relative_velocity_rtn_mps;
  std::optional<double> collision_probability;
  std::string collision_probability_method() const {
    return relative.value_or("COLLISION_PROBABILITY_METHOD");
  }
  // Combined hard-body radius from a comment "HBR = <value> [m]" anywhere in the message (a
  // common operator convention; CDM 1.0 has no keyword for it).
  std::optional<double> hard_body_radius_m;
};

// REF_FRAME values: Earth-fixed (ITRF and its realisations ITRF93, ITRF-2014, …, ECEF) or inertial
// (EME2000, GCRF, ICRF, TEME, TOD, MOD; a common rotation of both states leaves every probability
// unchanged). Anything else (RTN, a typo) is neither, and the reader refuses it.
bool is_earth_fixed_frame(std::string_view ref_frame);
bool is_inertial_frame(std::string_view ref_frame);

// An object's state at TCA in SI (m, m/s) as the encounter models take it: the message's state, with
// the velocity of an Earth-fixed frame made inertial by adding ω⊕ × r (the frame's rotation frozen
// at TCA: positions, RTN axes and relative geometry are then those of the inertial frame aligned
// with it at that instant).
Vec6d encounter_state_si(const CdmObject& object);

// Both objects' states (encounter_state_si) and RTN position covariances at TCA, with the given
// combined hard-body radius: the ConjunctionGeometry of a message. Checks nothing; assess()
// (sk/conjunction/assess.hpp) refuses unusable messages first.
ConjunctionGeometry geometry_at_tca(const Cdm& cdm, double hard_body_radius_m);

}  // namespace sk::conjunction
