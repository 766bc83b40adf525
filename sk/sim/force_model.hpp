// The one builder of the equations of motion for every job (`run` and `propagate`, truth and
// planning): it loads what a ForceModelConfig names — a gravity file or the embedded EGM96 field,
// an analytic (Montenbruck & Gill 2000, Meeus 1998) or JPL DE ephemeris, IERS EOP files, an
// atmosphere — and composes the sk::Dynamics of a spacecraft over a time span. The environment is
// built once per run and shared by all satellites.
#pragma once

#include <memory>
#include <string>

#include "sk/core/eop.hpp"
#include "sk/core/epoch.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/env/nrlmsise00.hpp"
#include "sk/sim/scenario.hpp"

namespace sk::sim {

// What every satellite's dynamics share: gravity field, ephemeris (cached), Earth rotation with its
// EOP, over [begin, end] (the rotation and the cache are exact, only slower, outside).
struct ForceModelEnvironment {
  ForceModelConfig config;
  std::shared_ptr<const SphericalHarmonicGravity> gravity_field;  // null below degree 2
  double gravity_gm = constants::gm_earth;
  std::string gravity_name;
  std::shared_ptr<const SunMoonEphemeris> ephemeris;  // null when nothing needs it
  std::shared_ptr<const EopTable> eop;                // null without EOP files
  std::shared_ptr<const EarthRotation> rotation;
  Epoch begin, end;
  // [msis, issue #16] NRLMSISE-00 (atmosphere = "nrlmsise00"): the truth's, driven by the
  // space-weather file day by day, and the planners', held at what was known on the run's first
  // day (SpaceWeatherTable::planning_inputs: no future flux or ap reaches a prediction).
  std::shared_ptr<const Nrlmsise00Atmosphere> nrlmsise00_truth;
  std::shared_ptr<const Nrlmsise00Atmosphere> nrlmsise00_planning;
};

// [msis, issue #16] Which dynamics make_dynamics builds: the truth's or a planner's prediction
// model (they differ only in the space weather NRLMSISE-00 sees).
enum class DynamicsRole { truth, planning };

// Which spans an environment serves.
struct EnvironmentSpan {
  Epoch run_begin, run_end;  // the run itself: EOP files must cover it
  Epoch begin, end;          // truth and predictions: the ephemeris cache, which a JPL file must cover
  // The Earth-rotation grid reaches this much further (the planners' luni-solar fits). Its begin
  // anchors the grid: keep it independent of the run's length.
  double rotation_before = 0.0, rotation_after = 0.0;
};

// Loads the configuration's files and checks that they cover their spans. `source` and the keys
// name the scenario in error messages. Throws InputError for unreadable or short files.
ForceModelEnvironment build_force_model(const ForceModelConfig& config, const std::string& source,
                                        const EnvironmentSpan& span);
// The same for a computation over [begin, end] only (propagate, tests).
ForceModelEnvironment build_force_model(const ForceModelConfig& config, const std::string& source,
                                        const Epoch& begin, const Epoch& end);

// The equations of motion of one spacecraft; srp_scale multiplies C_R (the SRP modelling error of
// de Bruijn 2017 §2.8; 1 for the planners' nominal model).
Dynamics make_dynamics(const ForceModelEnvironment& environment, const SpacecraftParameters& spacecraft,
                       double srp_scale = 1.0, DynamicsRole role = DynamicsRole::truth);

// EOP values at t (zero without EOP; the nearest tabulated values outside the table, as the
// rotation does).
EopValues eop_at(const ForceModelEnvironment& environment, const Epoch& t);

// The analytic ephemeris of the luni-solar mean-element offsets (geo::SlotPlanningEnvironment):
// the configured one when it is analytic, else Meeus 1998 (a JPL file's records rarely cover the
// planners' fit windows, which reach months beyond the run).
std::shared_ptr<const SunMoonEphemeris> analytic_ephemeris(const ForceModelConfig& config);

}  // namespace sk::sim
