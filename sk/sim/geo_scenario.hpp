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

// The convex planner of seed-002 §4 (sk/geo/convex_planner.hpp) and how the simulator uses it.
enum class ConvexMode {
  cycle,      // one plan per schedule cycle (e.g. 7 days, "6 out of 7"), executed in full (§4.4.3)
  receding,   // horizon `horizon`, re-planned every `replan_interval`, first part executed (§4.4.4)
  split,      // the conventional schedule with LP sub-problems per burn day (Table 4.5 "cvx", §4.4.1)
};
enum class FinalConstraint { free, fixed, window };

struct ConvexSettings {
  ConvexMode mode = ConvexMode::cycle;
  double step = 1080.0;  // s, optimisation step h
  int cer = 10;          // constraint enforcement ratio (= multiple-shooting segment)
  bool mean_elements = true;  // windows on x − x^o2m (else osculating)
  bool spp = false;           // centre the e-window and final e target on the SPP circle
  // Path windows (0 = none): e radius, i radius (rad), |ΔL| half-width (rad).
  double e_tolerance = 0.0, i_tolerance = 0.0, dl_tolerance = 4.0e-4;
  bool dn_window = false;               // path window dn_min ≤ Δn ≤ dn_max (rad/s)
  double dn_min = 0.0, dn_max = 0.0;
  FinalConstraint final_e = FinalConstraint::fixed, final_i = FinalConstraint::fixed,
                  final_dl = FinalConstraint::free;
  double final_e_tolerance = 0.0, final_i_tolerance = 0.0, final_dl_tolerance = 0.0;
  bool avoid_eclipse_firing = true;  // seed-002 Table 4.8
  double first_day_weight = 1.0;     // W_τ on the first burn day of a plan (< 1 prefers it)
  int polygon_sides = 32;
  // w_c of the window hinge slacks (m/s per unit of normalised violation at one node) and W_a of
  // the target slacks (seed-002 Problem 4.6: "high"; the thesis gives no values).
  // Default w_c: 0.1 m/s per node and half-width, so that an error-induced violation is recovered
  // over about a day instead of at the first node (which, with execution errors, feeds back into
  // new violations: docs/notes/geo.md).
  double window_weight = 0.1, target_weight = 1e3;
  double horizon = 86400.0;           // receding mode
  double replan_interval = 21600.0;   // receding mode
};

// Execution and modelling errors of seed-002 §2.8 (all zero = none).
struct ErrorSettings {
  double thrust_magnitude_sigma = 0.0;  // 1σ relative, 0.0167 in the thesis
  double thrust_direction_sigma = 0.0;  // rad, 0.5° in the thesis
  double srp_scale_bound = 0.0;         // truth SRP × (1 + U(−b, b)) per run, 0.15 in the thesis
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
  // The initial elements are mean elements (osculating = given + x^o2m at the epoch); with
  // initial_e_on_spp_circle their e is replaced by the SPP point of the epoch (strategy.spp_radius
  // towards the Sun), the start the seed-002 runs intend (Table 4.3 note).
  bool initial_elements_mean = false;
  bool initial_e_on_spp_circle = false;
  SpacecraftParameters spacecraft;
  maneuver::ThrusterLayout thrusters;
  std::string planner = "conventional";
  maneuver::OperationsSchedule schedule;
  geo::ConventionalPlannerSettings conventional;
  ConvexSettings convex;
  ErrorSettings errors;
  MeanElementModel mean_elements = MeanElementModel::luni_solar_filtered;
  OrbitDeterminationSettings orbit_determination;
  std::uint64_t seed = 1;
  ForceModelSettings force_model;
  OutputSettings output;
};

// seed-002 Table 2.5 (RTN, m and m/s).
Mat6d table_2_5_od_covariance();

}  // namespace sk::sim
