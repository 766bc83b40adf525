// Everything a run needs, as value types (the content of a TOML scenario file, read by
// sk/io/scenario.hpp; examples/ documents every key): the time span, one force-model configuration
// shared by the truth and the planners, the truth integrator, one or more slots, and N satellites,
// each with its spacecraft, thrusters, initial state, planner, schedule, orbit-determination and
// execution-error models. `stationkeep run` runs it in the closed loop (sk/sim/closed_loop.hpp);
// `stationkeep propagate` propagates its satellites ballistically.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/collocation/relative_windows.hpp"
#include "sk/collocation/sensor_cones.hpp"
#include "sk/conjunction/catalogue.hpp"
#include "sk/conjunction/screening.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/geo/conventional_planner.hpp"
#include "sk/leo/aoc_planner.hpp"  // leo2 (issue #16): the aoc alternative
#include "sk/geo/convex_station_keeping.hpp"
#include "sk/geo/da_planner.hpp"  // planner `da` (issue #13)
#include "sk/geo/slot.hpp"
#include "sk/geo/slot_planning.hpp"
#include "sk/maneuver/schedule.hpp"
#include "sk/maneuver/thruster_layout.hpp"
#include "sk/orbit/states.hpp"
#include "sk/propagate/propagator.hpp"

namespace sk::sim {

// One force model for the truth and for the planners' predictions (the planners use the nominal
// SRP coefficient; the truth's may carry the SRP modelling error of ErrorSettings).
struct ForceModelConfig {
  std::string gravity = "embedded";  // "embedded" (EGM96 to 21×21 of sk/env) or a resolved file path
  int gravity_degree = 10;
  int gravity_order = 10;
  bool sun = true;
  bool moon = true;
  // "low-precision" (Montenbruck & Gill 2000 §3.3.2, de Bruijn 2017 Table 2.4), "meeus" (Meeus 1998)
  // or a resolved JPL DE file path.
  std::string ephemeris = "low-precision";
  bool srp = true;
  ShadowModel shadow = ShadowModel::Conical;
  std::vector<std::string> eop_files;  // resolved paths; empty = no EOP (UT1 = UTC, no polar motion)
  std::string atmosphere = "none";     // "none", "exponential", "harris-priester", "nrlmsise00"
  // [msis, issue #16] The CSSI space-weather file (resolved path) that drives NRLMSISE-00.
  std::string space_weather;
  double earth_rotation_node_spacing = 21600.0;  // s, see sk/dynamics/earth_rotation.hpp
  // [leodrift, issue #16] "none" or "solid_earth" (IERS 2010 step 1, sk/dynamics/solid_earth_tides.hpp).
  std::string tides = "none";
};

struct SpacecraftParameters {
  double mass = 3000.0;          // kg, wet mass at the epoch
  double srp_area = 120.0;       // m²
  double reflectivity = 1.2;     // C_R of the cannonball model
  double drag_area = 0.0;        // m²
  double drag_coefficient = 2.2;
  std::optional<double> propellant_mass;  // kg on board when stated (0 is a stated empty tank)
  bool mass_depletion = false;   // de Bruijn 2017 keeps the mass constant
};

// Where a satellite starts.
struct InitialState {
  enum class Kind {
    synchronous,           // synchronous elements relative to the satellite's slot (de Bruijn 2017 eq. 2.6)
    cartesian,             // position and velocity in a named frame
    geostationary_at_rest,  // at rest in ITRF above a longitude/latitude
    aoc_reference           // leo2 (issue #16): the aoc planner's guidance orbit at the epoch
  };
  Kind kind = Kind::synchronous;
  // synchronous: the elements, their frame (CIRS with the ERA, or EME2000 with GMST 1982), and
  // whether they are mean elements (osculating = given + x^o2m of the epoch), with e optionally put
  // on the SPP circle towards the Sun (the start de Bruijn 2017's runs intend, Table 4.3 note; the
  // given e_x, e_y are then an offset from the SPP point).
  orbit::SynchronousElements elements;
  bool eme2000 = false;
  bool mean = false;
  bool e_on_spp_circle = false;
  // cartesian
  std::string frame = "GCRF";
  Vec6d state = Vec6d::Zero();  // m, m/s
  // geostationary_at_rest: radius 0 = (GM/ω²)^(1/3) with the gravity model's GM.
  double longitude = 0.0, latitude = 0.0, radius = 0.0;
  double rotation_rate = constants::earth_rotation_rate;
};

enum class OrbitDeterminationModel { perfect, covariance };

struct OrbitDeterminationSettings {
  OrbitDeterminationModel model = OrbitDeterminationModel::perfect;
  // RTN position/velocity error covariance (m², m²/s, m²/s²), de Bruijn 2017 Table 2.5 by default.
  Mat6d covariance_rtn = Mat6d::Zero();
};

// Execution and modelling errors of de Bruijn 2017 §2.8 (all zero = none).
struct ErrorSettings {
  double thrust_magnitude_sigma = 0.0;  // 1σ relative, 0.0167 in the thesis
  double thrust_direction_sigma = 0.0;  // rad, 0.5° in the thesis
  double srp_scale_bound = 0.0;         // truth SRP × (1 + U(−b, b)) per run, 0.15 in the thesis
};

// Planner settings, one alternative per planner (sk/sim/planners.cpp builds them): none (free
// drift), the conventional planner, the convex planner, the DA planner (Carcano 2022, issue #13).
struct NoPlanner {};
struct ConventionalSettings {
  geo::ConventionalPlannerSettings planner;
  geo::MeanElementModel mean_elements = geo::MeanElementModel::luni_solar_filtered;
};
// leo2 (issue #16): leo::AocSettings, the LEO ground-track control of Cavallari 2019; geo::DaSettings,
// the DA optimal control of Carcano 2022 (issue #13).
using PlannerSettings = std::variant<NoPlanner, ConventionalSettings, geo::ConvexSettings, leo::AocSettings,
                                     geo::DaSettings>;
std::string_view planner_name(const PlannerSettings& settings);  // "none", "conventional", "convex", "aoc", "da"

struct SlotSettings {
  std::string name;
  geo::Slot slot;
  // How the planners of this slot fit their luni-solar offsets (geo::SlotPlanningEnvironment).
  geo::LuniSolarFit luni_solar_fit = geo::LuniSolarFit::yearly;
  double luni_solar_window = 2.0 * 365.25 * 86400.0;  // centred fit only
};

// A sensor whose cone the other satellites of the fleet must avoid (de Bruijn 2017 Table 3.1, C3/C4):
// the run reports each sensor's smallest off-boresight angle to any other satellite.
struct SensorSettings {
  std::string name;
  collocation::SensorCone cone;  // boresight in the carrier's RTN frame, half-angle
};

struct SatelliteScenario {
  std::string name;
  std::string object_id = "UNKNOWN";  // international designator for the OEM
  std::optional<std::size_t> slot;  // index into Scenario::slots (required by the GEO planners)
  SpacecraftParameters spacecraft;
  maneuver::ThrusterLayout thrusters;
  InitialState initial_state;
  PlannerSettings planner;
  // A fleet follower keeps relative windows to its leader's predicted trajectory (de Bruijn 2017
  // Problem 5.1); the leader is an earlier satellite of the same slot. Convex planner only.
  std::optional<collocation::FollowerWindows> follow;
  std::vector<SensorSettings> sensors;
  maneuver::OperationsSchedule schedule;
  OrbitDeterminationSettings orbit_determination;
  ErrorSettings errors;
};

struct OutputSettings {
  std::string directory = "out";
  double timeline_step = 3600.0;   // s between timeline.csv rows
  double ephemeris_step = 3600.0;  // s between ephemeris.oem records
};

// The conjunction pipeline of every planning cycle (the [conjunctions] section): after a satellite
// plans, its predicted trajectory (orbit-determination estimate and planned burns, planning force
// model) is screened over the look-ahead against the catalogue and the fleet's other satellites
// (sk/conjunction/screening); each close approach is assessed (2D Pc of the combined covariance:
// the satellite's orbit-determination covariance and the object's own, sk/conjunction/catalogue);
// and, above the Pc threshold, an avoidance manoeuvre is designed and merged into the plan.
struct ConjunctionSettings {
  // Every object with its trajectory over [epoch − 1 d, end + look_ahead + 1 d] (an ephemeris may
  // cover less: it is screened where it is defined).
  std::vector<conjunction::CatalogueObject> catalogue;
  std::vector<std::string> files;  // where they came from, for the results
  conjunction::ScreeningVolume volume;
  double look_ahead = 7.0 * 86400.0;  // s after each planning epoch
  // s: how often the plan is screened: at the first planning epoch at least this long after the last
  // screening (operators screen once to a few times a day; a LEO planner plans at every node).
  // 0: at every planning epoch.
  double screening_interval = 0.0;
  double coarse_step = 600.0;         // s, the screening sieve (sk/conjunction/screening.hpp)
  double fine_step = 20.0;            // s
  double hard_body_radius = 20.0;     // m, combined
  double pc_threshold = 1e-4;         // avoidance is designed above it
  std::string method = "foster";      // the Pc method the threshold applies to
  // Avoidance above the threshold (sk/cam/avoidance.hpp, Dani 2022): "none" (report only), "geo"
  // (GEO station keeping with avoidance, ch. 4), "ptpm" or "ptom" (LEO, §3.1/§3.4). The design
  // raises the squared Mahalanobis distance at TCA to the value of avoidance_pc_limit with an
  // energy-optimal low-thrust profile of at most avoidance_max_acceleration.
  std::string avoidance = "none";
  double avoidance_pc_limit = 1e-6;             // Dani 2022's default
  double avoidance_max_acceleration = 6.7e-5;   // m/s², Dani 2022's GEO value
  double avoidance_isp = 0.0;                   // s; 0: the satellite's first thruster's
  // Issue #17 item 4: fleet members screened against each other. A collocated
  // fleet sits inside the catalogue volume most of the time, so a pair is screened with its own
  // sphere of this radius (m; 0: not screened) and each approach inside it assessed by Hall's
  // 3D-Nc method (sk/conjunction/probability_hall3d) against pc_threshold (report only).
  double fleet_screening_distance = 0.0;
};

struct Scenario {
  std::string name = "scenario";
  std::string source;  // the file it came from ("<embedded default scenario>" for the default)
  Epoch epoch;
  double duration = 364.0 * 86400.0;  // s
  ForceModelConfig force_model;
  propagate::IntegratorSettings truth_integrator;  // RK4 at 108 s by default (de Bruijn 2017 Table 4.2)
  std::vector<SlotSettings> slots;
  std::vector<SatelliteScenario> satellites;  // planned in this order (a fleet's leader first)
  std::uint64_t seed = 1;  // of every random stream of the run (sk/core/random.hpp)
  OutputSettings output;
  std::optional<ConjunctionSettings> conjunctions;

  Scenario();
  Epoch end() const { return epoch + duration; }
};

// de Bruijn 2017 Table 2.5 (RTN, m and m/s).
Mat6d table_2_5_od_covariance();

// Checks what the reader cannot check key by key (cross-references, planner/layout pairs, work
// sizes); throws InputError naming the source and key.
void check_scenario(const Scenario& scenario);

}  // namespace sk::sim
