// stationkeep run: the main job. Until the closed-loop simulator lands (issue #4), the embedded
// default is the foundation's job: a geostationary satellite at rest in ITRF above 19.2°E on
// 2010-03-01T10:00:00 UTC is propagated for one day (embedded EGM96 10×10, Meeus Sun and Moon, SRP
// with a conical shadow, RKF7(8)) and its state is printed in several frames.
#include <fmt/core.h>

#include <cmath>

#include "apps/commands.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/epoch.hpp"
#include "sk/core/frames.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/env/gravity.hpp"
#include "sk/orbit/spherical.hpp"
#include "sk/orbit/synchronous.hpp"
#include "sk/propagate/propagator.hpp"

namespace sk::app {
namespace {

constexpr double slot_longitude_deg = 19.2;

void print_state(const char* frame, const Vec6d& x) {
  fmt::print("  {:<8} r = [{:16.6f} {:16.6f} {:16.6f}] km   v = [{:12.9f} {:12.9f} {:12.9f}] km/s\n",
             frame, x[0] / 1e3, x[1] / 1e3, x[2] / 1e3, x[3] / 1e3, x[4] / 1e3, x[5] / 1e3);
}

int run_default_drift() {
  const Epoch start = Epoch::from_calendar(2010, 3, 1, 10, 0, 0.0, TimeScale::UTC);
  const Epoch end = start + constants::seconds_per_day;

  const GravityModel model = default_gravity_model();
  Dynamics dyn;
  dyn.reference_epoch = start;
  dyn.gravity_field = std::make_shared<SphericalHarmonicGravity>(model, 10, 10);
  dyn.earth_rotation = std::make_shared<EarthRotation>(start - 3600.0, end + 3600.0,
                                                       EarthOrientationSource{});
  dyn.ephemeris = make_meeus_ephemeris();
  dyn.sun_gravity = dyn.moon_gravity = true;
  dyn.solar_radiation_pressure = true;
  dyn.shadow = ShadowModel::Conical;
  dyn.spacecraft = Spacecraft{.mass = 3000.0, .srp_area = 120.0, .cr = 1.2};

  // At rest in ITRF above the slot on the equator, at the geostationary radius of the field's GM.
  const double radius = std::cbrt(model.gm / (constants::earth_rotation_rate * constants::earth_rotation_rate));
  const double lon = slot_longitude_deg * constants::deg;
  Vec6d x_itrf;
  x_itrf << radius * std::cos(lon), radius * std::sin(lon), 0.0, 0.0, 0.0, 0.0;
  const Vec6d x0 = transform_state(x_itrf, Frame::ITRF, Frame::GCRF, start);

  propagate::PropagationRequest request;
  request.start = start;
  request.end = end;
  request.initial_state = x0;
  const propagate::PropagationResult result =
      propagate::propagate(dyn, propagate::IntegratorSettings{}, request);
  const Vec6d xf = result.final_state.state;

  fmt::print("stationkeep: default job (until the station-keeping simulator lands): one day of free\n"
             "drift of a geostationary satellite at {:.1f}°E, {} → {} UTC\n",
             slot_longitude_deg, start.to_iso(), end.to_iso());
  fmt::print("force model: {} {}×{}, Sun and Moon (Meeus), SRP (C_r 1.2, 120 m², 3000 kg, conical "
             "shadow); RKF7(8), {} steps\n",
             model.name, 10, 10, result.steps);
  fmt::print("Earth orientation: no EOP file given, so UT1−UTC, polar motion and dX/dY are zero\n\n");
  fmt::print("final state:\n");
  for (Frame f : {Frame::GCRF, Frame::EME2000, Frame::MOD, Frame::TOD, Frame::TEME, Frame::ITRF}) {
    print_state(std::string(to_string(f)).c_str(), transform_state(xf, Frame::GCRF, f, end));
  }
  const Vec6d xf_itrf = transform_state(xf, Frame::GCRF, Frame::ITRF, end);
  const orbit::SphericalState<double> sph = orbit::ecef_to_spherical(
      orbit::CartesianState<double>{xf_itrf.head<3>(), xf_itrf.tail<3>()});
  fmt::print("\nEarth-fixed: longitude {:.6f}°E, latitude {:.6f}°, radius {:.3f} km, drift {:.3e} °/day\n",
             sph.lon / constants::deg, sph.lat / constants::deg, sph.r / 1e3,
             sph.lon_dot / constants::deg * constants::seconds_per_day);
  const Vec6d xf_tod = transform_state(xf, Frame::GCRF, Frame::TOD, end);
  const orbit::SynchronousElements s = orbit::cartesian_to_synchronous(
      orbit::CartesianState<double>{xf_tod.head<3>(), xf_tod.tail<3>()}, lon,
      greenwich_apparent_sidereal_angle_94(end));
  fmt::print("synchronous elements (TOD, GAST, slot {:.1f}°E): Δn = {:.4e} rad/s, e = ({:.4e}, {:.4e}), "
             "i = ({:.4e}, {:.4e}) rad, ΔL = {:.4e} rad\n",
             slot_longitude_deg, s.dn, s.ex, s.ey, s.ix, s.iy, s.dL);
  return exit_ok;
}

}  // namespace

void register_run(CLI::App& app) {
  auto* sub = app.add_subcommand("run", "Run the main job on a scenario (default: the embedded one)");
  sub->callback([] {
    const int code = run_default_drift();
    if (code != exit_ok) throw CLI::RuntimeError(code);
  });
}

}  // namespace sk::app
