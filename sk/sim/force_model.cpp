#include "sk/sim/force_model.hpp"

#include <algorithm>

#include "sk/core/error.hpp"
#include "sk/dynamics/ephemeris_cache.hpp"
#include "sk/dynamics/solid_earth_tides.hpp"  // [leodrift, issue #16]
#include "sk/env/atmosphere.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/env/gravity.hpp"
#include "sk/env/space_weather.hpp"

namespace sk::sim {

namespace {

bool needs_ephemeris(const ForceModelConfig& f) {
  return f.sun || f.moon || f.srp || f.atmosphere != "none" || f.tides != "none";  // [leodrift] tides
}

std::unique_ptr<SunMoonEphemeris> open_ephemeris(const std::string& name) {
  if (name == "meeus") return make_meeus_ephemeris();
  if (name == "low-precision") return make_low_precision_ephemeris();
  return make_jpl_ephemeris(name);
}

}  // namespace

ForceModelEnvironment build_force_model(const ForceModelConfig& config, const std::string& source,
                                        const Epoch& begin, const Epoch& end) {
  return build_force_model(config, source, EnvironmentSpan{begin, end, begin, end});
}

ForceModelEnvironment build_force_model(const ForceModelConfig& f, const std::string& source,
                                        const EnvironmentSpan& span) {
  const Epoch& begin = span.begin;
  const Epoch& end = span.end;
  ForceModelEnvironment env;
  env.config = f;
  env.begin = begin;
  env.end = end;

  const GravityModel model = f.gravity == "embedded" ? default_gravity_model() : read_gravity_model(f.gravity);
  if (f.gravity_degree > model.max_degree || f.gravity_order > model.max_order)
    throw InputError(source, 0, "force_model.gravity_degree",
                     "the gravity field " + model.name + " stops at degree " + std::to_string(model.max_degree) +
                         " and order " + std::to_string(model.max_order));
  env.gravity_gm = model.gm;
  env.gravity_name = model.name;
  if (f.gravity_degree >= 2)
    env.gravity_field = std::make_shared<const SphericalHarmonicGravity>(model, f.gravity_degree, f.gravity_order);

  EarthOrientationSource orientation;
  if (!f.eop_files.empty()) {
    auto table = std::make_shared<const EopTable>(EopTable::read(f.eop_files));
    // The run itself must be covered; the planners' predictions and the rotation grid reach beyond
    // it, where the nearest tabulated values are held (what an operator's predicted EOP would
    // give to far better than the planning needs).
    for (const Epoch& t : {span.run_begin, span.run_end})
      if (t < table->first_epoch() || t > table->last_epoch())
        throw InputError(source, 0, "force_model.eop",
                         "the EOP files cover " + table->first_epoch().to_iso(TimeScale::UTC, 0) + " to " +
                             table->last_epoch().to_iso(TimeScale::UTC, 0) + " UTC, the run needs " +
                             span.run_begin.to_iso(TimeScale::UTC, 0) + " to " + span.run_end.to_iso(TimeScale::UTC, 0));
    // A gap inside the run (a year missing between two files) is refused, naming it, now rather
    // than at the first query inside it.
    for (Epoch t = span.run_begin; t < span.run_end; t = t + 86400.0) (void)table->at(t);
    (void)table->at(span.run_end);
    env.eop = table;
    orientation = [table](const Epoch& t) {
      const Epoch tc = t < table->first_epoch() ? table->first_epoch() : t > table->last_epoch() ? table->last_epoch() : t;
      const EopValues v = table->at(tc);
      return EarthOrientationSample{v.dut1, v.xp, v.yp, v.dx, v.dy};
    };
  }
  // The grid is anchored at its begin: callers keep that independent of the run's length, so that
  // the rotation (and every plan) is the same bit for bit in a longer run.
  env.rotation = std::make_shared<const EarthRotation>(begin - span.rotation_before, end + span.rotation_after,
                                                       orientation, f.earth_rotation_node_spacing);

  if (needs_ephemeris(f)) {
    std::shared_ptr<const SunMoonEphemeris> raw = open_ephemeris(f.ephemeris);
    if (f.ephemeris != "meeus" && f.ephemeris != "low-precision") {
      // A JPL file must hold the whole span (its reader throws outside its records; say so now).
      try {
        for (const Epoch& t : {begin, end}) (void)raw->sun(t);
      } catch (const Error& e) {
        throw InputError(source, 0, "force_model.ephemeris",
                         "the ephemeris file " + f.ephemeris + " does not cover " + begin.to_iso(TimeScale::UTC, 0) +
                             " to " + end.to_iso(TimeScale::UTC, 0) + " UTC: " + e.what());
      }
    }
    // Sampled every 2 h and interpolated (8-point Lagrange): far cheaper per derivative evaluation
    // than the series or the Chebyshev records; error measured in test_ephemeris_cache.cpp.
    env.ephemeris = std::make_shared<const CachedSunMoonEphemeris>(raw, begin, end);
  }
  // [msis, issue #16] NRLMSISE-00 and its space weather: the file must hold the whole
  // run; refused now, naming the file's span, not mid-run.
  if (f.atmosphere == "nrlmsise00") {
    auto weather = std::make_shared<const SpaceWeatherTable>(SpaceWeatherTable::read(f.space_weather));
    if (span.run_begin < weather->first_epoch() || span.run_end > weather->last_epoch())
      throw InputError(source, 0, "force_model.space_weather",
                       "the space weather file " + f.space_weather + " serves NRLMSISE-00 from " +
                           weather->first_epoch().to_iso(TimeScale::UTC, 0) + " to " +
                           weather->last_epoch().to_iso(TimeScale::UTC, 0) + " UTC, the run needs " +
                           span.run_begin.to_iso(TimeScale::UTC, 0) + " to " + span.run_end.to_iso(TimeScale::UTC, 0));
    env.nrlmsise00_truth = std::make_shared<const Nrlmsise00Atmosphere>(weather);
    env.nrlmsise00_planning =
        std::make_shared<const Nrlmsise00Atmosphere>(Nrlmsise00Atmosphere::frozen_at(weather, span.run_begin));
  }
  return env;
}

Dynamics make_dynamics(const ForceModelEnvironment& env, const SpacecraftParameters& sc, double srp_scale,
                       DynamicsRole role) {
  const ForceModelConfig& f = env.config;
  Dynamics d;
  d.reference_epoch = env.rotation->reference();
  d.earth_rotation = env.rotation;
  d.ephemeris = env.ephemeris;
  d.spacecraft.mass = sc.mass;
  d.spacecraft.srp_area = sc.srp_area;
  d.spacecraft.cr = sc.reflectivity * srp_scale;
  d.spacecraft.drag_area = sc.drag_area;
  d.spacecraft.cd = sc.drag_coefficient;
  ForceSelection forces;
  forces.gravity_field = env.gravity_field;
  forces.central_gm = env.gravity_gm;
  forces.sun = f.sun;
  forces.moon = f.moon;
  forces.srp = f.srp;
  forces.shadow = f.shadow;
  if (f.atmosphere == "exponential") {
    forces.density = [](const Epoch&, const Vec3d&, const Vec3d& r_itrf, const Vec3d&) { return exponential_density_at(r_itrf); };
  } else if (f.atmosphere == "harris-priester") {
    forces.density = [](const Epoch&, const Vec3d& r, const Vec3d&, const Vec3d& sun) { return harris_priester_density(r, sun); };
  } else if (f.atmosphere == "nrlmsise00") {  // [msis, issue #16]
    std::shared_ptr<const Nrlmsise00Atmosphere> model =
        role == DynamicsRole::truth ? env.nrlmsise00_truth : env.nrlmsise00_planning;
    if (!model) throw InternalError("make_dynamics: NRLMSISE-00 selected but not loaded by build_force_model");
    forces.density = [model](const Epoch& t, const Vec3d&, const Vec3d& r_itrf, const Vec3d&) {
      return model->density(t, r_itrf);
    };
  }
  add_forces(d, forces);
  // [leodrift, issue #16] Solid-Earth tides on the field's GM and reference radius.
  if (f.tides == "solid_earth") {
    SolidEarthTideSettings tides;
    tides.gm_earth = env.gravity_gm;
    if (env.gravity_field) tides.radius = env.gravity_field->radius();
    d.add(std::make_shared<const SolidEarthTides>(tides));
  } else if (f.tides != "none") {
    throw InternalError("make_dynamics: unknown tides model '" + f.tides + "'");
  }
  validate(d);
  return d;
}

EopValues eop_at(const ForceModelEnvironment& env, const Epoch& t) {
  if (!env.eop) return {};
  const EopTable& table = *env.eop;
  const Epoch tc = t < table.first_epoch() ? table.first_epoch() : t > table.last_epoch() ? table.last_epoch() : t;
  return table.at(tc);
}

std::shared_ptr<const SunMoonEphemeris> analytic_ephemeris(const ForceModelConfig& f) {
  if (f.ephemeris == "low-precision") return make_low_precision_ephemeris();
  return make_meeus_ephemeris();
}

}  // namespace sk::sim
