// Drag with NRLMSISE-00 as the force-model builder composes it ([force_model] atmosphere =
// "nrlmsise00"), against an independent evaluation of the drag law at the same point:
// a = −½ ρ (C_D A / m) |v_rel| v_rel with v_rel = v − ω⊕ × r (Montenbruck & Gill 2000 eq. 3.97),
// ρ from the model called directly on the same Earth-fixed position (ERFA's rotation through the
// dynamics' environment), and the planners' variant (space weather of the first day only) against
// the model called with the indices read by eye from the file.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sk/core/constants.hpp"
#include "sk/dynamics/force_models.hpp"
#include "sk/env/nrlmsise00.hpp"
#include "sk/sim/force_model.hpp"

namespace sk {
namespace {

const std::string weather_file =
    std::string(SK_SHARED_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2_snapshot_20200224.txt";

TEST(Nrlmsise00Drag, MatchesTheDragLawWithTheModelAtTheSamePoint) {
  sim::ForceModelConfig f;
  f.gravity_degree = 2;
  f.gravity_order = 0;
  f.sun = f.moon = f.srp = false;
  f.atmosphere = "nrlmsise00";
  f.space_weather = weather_file;
  const Epoch begin = Epoch::from_calendar(2019, 6, 1), end = Epoch::from_calendar(2019, 6, 3);
  const sim::ForceModelEnvironment env = sim::build_force_model(f, "test", begin, end);
  sim::SpacecraftParameters sc;
  sc.mass = 150.0;
  sc.drag_area = 1.0;
  sc.drag_coefficient = 2.2;
  const Dynamics truth = sim::make_dynamics(env, sc);
  const Dynamics planning = sim::make_dynamics(env, sc, 1.0, sim::DynamicsRole::planning);
  const auto* drag = truth.find<AtmosphericDrag>();
  const auto* planning_drag = planning.find<AtmosphericDrag>();
  ASSERT_NE(drag, nullptr);
  ASSERT_NE(planning_drag, nullptr);

  const SpaceWeatherTable table = SpaceWeatherTable::read(weather_file);
  const Nrlmsise00Atmosphere model(std::make_shared<const SpaceWeatherTable>(table));
  // A 689 km sun-synchronous orbit (mission B1 of Cavallari 2019 Table 2.3), at several points.
  const double a = constants::earth_radius + 689e3;
  const double n = std::sqrt(constants::gm_earth / (a * a * a));
  const double inc = 98.1 * constants::deg;
  double worst = 0.0;
  for (int k = 0; k < 12; ++k) {
    const double t = 36000.0 + 2000.0 * k;
    const double u = 0.7 * k;
    const Vec3d r = a * Vec3d(std::cos(u), std::sin(u) * std::cos(inc), std::sin(u) * std::sin(inc));
    const Vec3d v = a * n * Vec3d(-std::sin(u), std::cos(u) * std::cos(inc), std::cos(u) * std::sin(inc));
    const DynamicsEnvironment e = environment_at(truth, t);
    const Vec3d r_itrf = e.gcrf_to_itrf * r;
    const double rho = model.density(e.epoch, r_itrf);
    const Vec3d v_rel = v - e.earth_angular_velocity.cross(r);
    const Vec3d expected = -0.5 * rho * (sc.drag_coefficient * sc.drag_area / sc.mass) * v_rel.norm() * v_rel;
    const Vec3d got = drag->acceleration(truth, e, r, v, sc.mass);
    worst = std::max(worst, (got - expected).norm() / expected.norm());
    // 689 km near solar minimum: 1e-14 to 1e-13 kg/m³, ~1e-9 m/s² for B = 0.0147 m²/kg.
    EXPECT_GT(rho, 1e-15);
    EXPECT_LT(rho, 1e-12);

    // The planners' model: the indices of 2019-05-31, the day before the run, for every epoch —
    // from the file's line "2019 05 31 ... Ap 4 ... F10.7obs 68.7  Ctr81 69.2  Lst81 71.9".
    Nrlmsise00Input in = model.input_at(e.epoch, r_itrf);
    in.f107 = 68.7;
    in.f107a = 71.9;
    in.ap = 4.0;
    in.ap_history.fill(4.0);
    const double rho_planning = nrlmsise00(in, Nrlmsise00Switches::ap_history()).mass_density_with_anomalous_o;
    const DynamicsEnvironment ep = environment_at(planning, t);
    EXPECT_NEAR(planning_drag->density(ep, r) / rho_planning, 1.0, 1e-12);
  }
  // Same formula, same density: agreement to rounding (the components sum in another order).
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace sk
