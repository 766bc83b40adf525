// Everything one closed-loop GEO station-keeping run needs (the content of a TOML scenario, see
// sk/io/geo_scenario.hpp and examples/geo-default.toml): epoch and span, slot, satellite, thrusters,
// strategy and schedule, orbit-determination error model (seed-002 Table 2.5), force model, outputs.
#pragma once

#include <cstdint>
#include <string>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/geo/conventional_planner.hpp"
#include "sk/geo/slot.hpp"
#include "sk/maneuver/schedule.hpp"
#include "sk/maneuver/thruster_layout.hpp"
#include "sk/orbit/states.hpp"

namespace sk::sim {

struct SpacecraftParameters {
  double mass = 3000.0;          // kg, wet mass at the epoch
  double srp_area = 120.0;       // m²
  double reflectivity = 1.2;     // C_R of the cannonball model
  double propellant_mass = 0.0;  // kg available; the run reports what is used
  bool mass_depletion = false;   // seed-002 keeps the mass constant
};

struct ForceModelSettings {
  int gravity_degree = 10;
  int gravity_order = 10;
  bool sun = true;
  bool moon = true;
  bool srp = true;
  bool eclipses = true;
  double step = 108.0;  // s, fixed RK4 step of the truth propagator (seed-002 Table 4.2)
};

// What the planner's "mean" elements are: the one-day average of the osculating elements, or
// that average minus the long-period luni-solar offsets of seed-002 §2.4 / Table 2.1 (the thesis's
// choice: those terms are left uncontrolled).
enum class MeanElementModel { daily_average, luni_solar_filtered };

enum class InitialElementFrame { cirs, eme2000 };

enum class OrbitDeterminationModel { perfect, covariance };

struct OrbitDeterminationSettings {
  OrbitDeterminationModel model = OrbitDeterminationModel::perfect;
  // RTN position/velocity error covariance (m², m²/s, m²/s²), seed-002 Table 2.5 by default.
  Mat6d covariance_rtn = Mat6d::Zero();
};

struct OutputSettings {
  std::string directory = "out";
  double timeline_step = 3600.0;   // s between timeline.csv rows
  double ephemeris_step = 3600.0;  // s between ephemeris.oem records
};

struct GeoScenario {
  std::string name = "geo";
  std::string source;  // file the scenario came from ("<embedded default>" for the default)
  Epoch epoch;
  double duration = 364.0 * 86400.0;  // s
  geo::Slot slot;
  orbit::SynchronousElements initial_elements;  // osculating, relative to the slot at the epoch
  // Frame the initial elements are given in: CIRS with the Earth rotation angle (true equator, the
  // frame the simulator works in), or EME2000 with the Greenwich mean sidereal angle (seed-002 §2.1).
  InitialElementFrame initial_frame = InitialElementFrame::cirs;
  SpacecraftParameters spacecraft;
  maneuver::ThrusterLayout thrusters;
  std::string planner = "conventional";
  maneuver::OperationsSchedule schedule;
  geo::ConventionalPlannerSettings conventional;
  MeanElementModel mean_elements = MeanElementModel::luni_solar_filtered;
  OrbitDeterminationSettings orbit_determination;
  std::uint64_t seed = 1;
  ForceModelSettings force_model;
  OutputSettings output;
};

// seed-002 Table 2.5 (RTN, m and m/s).
Mat6d table_2_5_od_covariance();

}  // namespace sk::sim
