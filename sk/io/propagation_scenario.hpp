// Propagation scenarios: the TOML file read by `stationkeep propagate` ([time], [spacecraft],
// [initial_state], [force_model], [integrator], [output]; units in the key names; unknown keys, wrong
// types and impossible values are rejected with the file, line and key), and the translation of a
// scenario into the Dynamics and PropagationRequest of sk/propagate. The structs are meant to be
// reused by scenario formats that extend this one (GEO station keeping adds slot, thrusters, ...).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sk/core/eop.hpp"
#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/propagate/propagator.hpp"

namespace sk::io {

struct InitialStateSpec {
  enum class Kind { Cartesian, GeostationaryAtRest };
  Kind kind = Kind::Cartesian;
  std::string frame = "GCRF";   // Cartesian: any frame parse_frame() accepts
  Vec6d state = Vec6d::Zero();  // Cartesian, SI
  // GeostationaryAtRest: at rest in ITRF (zero ITRF velocity) above this longitude and latitude, at
  // `radius` (0: (GM/ω²)^(1/3) with the gravity model's GM and ω = rotation_rate).
  double longitude = 0.0;  // rad
  double latitude = 0.0;   // rad
  double radius = 0.0;     // m
  double rotation_rate = 7.292115e-5;  // rad/s
};

struct ForceModelSpec {
  std::string gravity = "default";  // "default" (embedded EGM96 10×10) or a path (resolved)
  int gravity_degree = 10;
  int gravity_order = 10;
  bool sun = true;
  bool moon = true;
  std::string ephemeris = "meeus";  // "meeus", "low-precision" or a JPL DE path (resolved)
  bool srp = true;
  ShadowModel shadow = ShadowModel::Conical;
  std::vector<std::string> eop_files;  // resolved paths; empty = no EOP (all zero)
  std::string atmosphere = "none";     // "none", "exponential", "harris-priester"
  double earth_rotation_node_spacing = 21600.0;  // s, see sk/dynamics/earth_rotation.hpp
};

struct OutputSpec {
  double step = 3600.0;  // s
  std::string object_name = "SATELLITE";
  std::string object_id = "UNKNOWN";
};

struct PropagationScenario {
  std::string source_file;
  std::string name = "propagation";
  Epoch epoch;
  double duration = 86400.0;  // s
  Spacecraft spacecraft;
  InitialStateSpec initial_state;
  ForceModelSpec force_model;
  propagate::IntegratorSettings integrator;
  OutputSpec output;
};

// Relative paths in the file are resolved relative to the file's directory.
PropagationScenario read_propagation_scenario(const std::string& path);
PropagationScenario parse_propagation_scenario(const std::string& text, const std::string& source_name,
                                               const std::string& base_directory);

struct PropagationSetup {
  Dynamics dynamics;
  propagate::PropagationRequest request;
  std::shared_ptr<const EopTable> eop;  // null without EOP files
  double gravity_gm = 0.0;
};

// Reads the gravity, ephemeris and EOP files and builds everything a propagation needs; the initial
// state is converted to GCRF. Throws InputError for unreadable files.
PropagationSetup build_propagation(const PropagationScenario& scenario);

// EOP values at t (zero without a table).
EopValues eop_at(const PropagationSetup& setup, const Epoch& t);

}  // namespace sk::io
