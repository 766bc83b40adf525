// The DA solution of the energy-optimal arc (sk/geo/da_eop_map.hpp, Carcano 2022 §3.3.2) against
// single shooting (the thesis's "exact" reference, §3.3.1): at δ = 0 the map gives the ballistic
// costates (zero); for an end-of-drift start the costates of the order-k map approach the shooting
// costates and the target error of the flown arc falls as the order grows (digest §8 item 9/14).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sk/core/constants.hpp"
#include "sk/geo/da_eop_map.hpp"
#include "sk/geo/da_targets.hpp"

namespace {

using namespace sk;
using namespace sk::geo;

const Epoch kEpoch = Epoch::from_calendar(2023, 1, 1);

TEST(DaEopMap, ZeroDeviationGivesTheBallisticCostates) {
  const SeedModel m = make_seed_model(SeedModelParameters{}, kEpoch);
  const Vec6d xn = nominal_slot_state(m, 60.0 * constants::deg, m.length_unit());
  const EopMap map = build_eop_map(m, 2.0, 86400.0, xn, 2);
  const Vec6d l = eop_costate_from_map(map, xn, map.ballistic_final);
  EXPECT_LT(l.cwiseAbs().maxCoeff(), 1e-18);
}

TEST(DaEopMap, OrderConvergesToShooting) {
  const SeedModel m = make_seed_model(SeedModelParameters{}, kEpoch);
  const SeedBox box;
  const Vec6d xn = nominal_slot_state(m, box.longitude, m.length_unit());
  // An end-of-drift start and a target, both inside the box (as in a cycle), 20 days in.
  Vec6d ps, pt;
  ps << 42165.0e3, 59.95 * constants::deg, 0.05 * constants::deg, 0.2, -2e-7 * constants::deg, 3e-7 * constants::deg;
  pt << 42165.2e3, 60.035 * constants::deg, -0.033 * constants::deg, -0.05, -1e-7 * constants::deg, -1e-6 * constants::deg;
  const Vec6d xs = seed_from_physical(m, ps), xt = seed_from_physical(m, pt);
  const double t0 = 20.0 * 86400.0 / m.time_unit();
  const EopArc shoot = solve_eop_shooting(m, t0, 86400.0, xs, xt, 3000.0);
  ASSERT_TRUE(shoot.converged);
  double previous_error = 1e300, previous_costate = 1e300;
  for (int order = 1; order <= 3; ++order) {
    const EopMap map = build_eop_map(m, t0, 86400.0, xn, order);
    const Vec6d l = eop_costate_from_map(map, xs, xt);
    const EopArc flown = propagate_eop_arc(m, t0, 86400.0, xs, l, xt, 3000.0);
    const Vec6d err = seed_to_physical(m, flown.final_state) - seed_to_physical(m, xt);
    const double position_error = std::hypot(err[0], 42164e3 * std::hypot(err[1], err[2]));
    const double costate_error = (l - shoot.costate0).norm() / shoot.costate0.norm();
    // (The map's build time is measured by bench/da_control.cpp, not here.)
    std::printf("order %d: target position error %.3f m, costate error %.3e, dv %.4f (shooting %.4f) m/s\n", order,
                position_error, costate_error, flown.delta_v, shoot.delta_v);
    // The digest's "map error falls with the order": for deviations of ≈ 1e-3 of the state's scale
    // (1 km in r, 0.05° in the angles) each order must gain at least a factor 100 on the costates
    // (measured ≈ 1000, the size of the deviation) and improve the flown arc's target error.
    EXPECT_LT(position_error, previous_error) << order;
    EXPECT_LT(costate_error, 0.01 * previous_costate) << order;
    previous_error = position_error;
    previous_costate = costate_error;
  }
  // Order 3: the flown arc reaches the target within 1 cm (measured 1 mm).
  EXPECT_LT(previous_error, 0.01);
}

// DA + STM (Carcano 2022 §3.3.3, Alg. 3.2/3.3): the autonomous order-4 map (geopotential only,
// built once about the slot's nominal state) and one STM correction in the full model. The
// autonomous map alone ignores a day of Sun, Moon and SRP (measured: 11 % costate error, 12.4 km
// miss); the STM correction — a Newton step on the full dynamics — must take most of that out: the
// miss falls by at least 10× and the costates move towards shooting's. Measured for this start: DA +
// STM misses by 242 m, the order-1 map of the full model by 55 m (docs/notes/da.md): per arc DA +
// STM is not better than order 1; the thesis's ranking (order 1 fails the box, DA + STM keeps it to
// 0.025°) is a statement on the year, checked by validation_da_table_3_5_slow.
TEST(DaEopMap, DaPlusStmCorrectsTheAutonomousMap) {
  const SeedModel m = make_seed_model(SeedModelParameters{}, kEpoch);
  const Vec6d xn = nominal_slot_state(m, 60.0 * constants::deg, m.length_unit());
  Vec6d ps, pt;
  ps << 42165.0e3, 59.95 * constants::deg, 0.05 * constants::deg, 0.2, -2e-7 * constants::deg, 3e-7 * constants::deg;
  pt << 42165.2e3, 60.035 * constants::deg, -0.033 * constants::deg, -0.05, -1e-7 * constants::deg, -1e-6 * constants::deg;
  const Vec6d xs = seed_from_physical(m, ps), xt = seed_from_physical(m, pt);
  const double t0 = 20.0 * 86400.0 / m.time_unit();
  const EopArc shoot = solve_eop_shooting(m, t0, 86400.0, xs, xt, 3000.0);
  ASSERT_TRUE(shoot.converged);
  auto miss = [&](const Vec6d& l) {
    const EopArc flown = propagate_eop_arc(m, t0, 86400.0, xs, l, xt, 3000.0);
    const Vec6d err = seed_to_physical(m, flown.final_state) - seed_to_physical(m, xt);
    return std::hypot(err[0], 42164e3 * std::hypot(err[1], err[2]));
  };
  const EopMap autonomous = build_autonomous_eop_map(m, 86400.0, xn, 4);
  const Vec6d l_gg = eop_costate_from_map(autonomous, xs, xt);
  const Vec6d l_stm = eop_costate_da_stm(m, autonomous, t0, xs, xt);
  const Vec6d l_1 = eop_costate_from_map(build_eop_map(m, t0, 86400.0, xn, 1), xs, xt);
  auto cerr = [&](const Vec6d& l) { return (l - shoot.costate0).norm() / shoot.costate0.norm(); };
  std::printf("autonomous only: costate error %.3e, miss %.1f m; DA+STM: %.3e, %.3f m; order 1: %.3e, %.3f m\n",
              cerr(l_gg), miss(l_gg), cerr(l_stm), miss(l_stm), cerr(l_1), miss(l_1));
  EXPECT_LT(cerr(l_stm), 0.1 * cerr(l_gg));
  EXPECT_LT(miss(l_stm), 0.1 * miss(l_gg));
}

}  // namespace
