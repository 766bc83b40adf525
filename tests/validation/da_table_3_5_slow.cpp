// Carcano 2022 Table 3.5 and §3.4: the year of energy-optimal arcs flown in the thesis's model by the
// four methods of §3.3 with the same targets (Alg. 3.1, sk/geo/da_targets.hpp) — single shooting
// (69.40 m/s), the order-2 map (71.56 m/s, "the same station keeping as shooting"), the autonomous
// order-4 map with one STM correction per cycle (Alg. 3.2/3.3, 72.79 m/s, the west edge violated by
// ≈ 0.025° for a few cycles) and the order-1 map (not reported: it fails the box). Each cycle drifts
// from where the previous arc actually ended (not from its target), so the errors of a method carry
// over, as in Alg. 3.3. The maps are expanded about the slot's nominal state x_n (§3.3.2, z0 = [x_n; 0]).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/geo/da_eop_map.hpp"
#include "sk/geo/da_model.hpp"
#include "sk/geo/da_shooting.hpp"
#include "sk/geo/da_targets.hpp"

namespace {

using namespace sk;
using namespace sk::geo;

struct YearResult {
  double delta_v = 0.0, burnt = 0.0;
  double west = 0.0, east = 0.0, lat = 0.0;  // deg, largest excursion beyond each edge during the drifts
  int arcs = 0;
  std::string failed;  // why the year could not be flown to its end (order 1: the arc asks more than the tank)
};

TEST(DaTable3_5, FourMethodsOverTheYear) {
  const Epoch t0 = Epoch::from_calendar(2023, 1, 1);
  const SeedModel m = make_seed_model(SeedModelParameters{}, t0);
  const SeedBox box;
  const double year = 365.0 * 86400.0 / m.time_unit();
  const double arc = 86400.0;
  const auto cycles = design_cycles(m, box, 0.0, year, arc, analytic_target(m, box, 1.0));
  const Vec6d xn = nominal_slot_state(m, box.longitude, m.length_unit());
  const EopMap autonomous = build_autonomous_eop_map(m, arc, xn, 4);

  auto fly = [&](const std::string& method) {
    YearResult r;
    double mass = 3000.0;
    Vec6d x = cycles[0].target;
    for (std::size_t k = 0; k + 1 < cycles.size(); ++k) {
      const auto& c = cycles[k];
      const double tc = c.start + c.free_drift / m.time_unit();
      if (tc + arc / m.time_unit() > year) break;
      const FreeDriftHistory drift =
          seed_free_drift_history(m, c.start, c.free_drift / m.time_unit(), x, step_count(c.free_drift, 3600.0), false);
      for (const Vec6d& s : drift.states) {
        const double dl = std::remainder(s[1] - box.longitude, 2.0 * constants::pi);
        r.west = std::max(r.west, (-dl - box.longitude_half_width) / constants::deg);
        r.east = std::max(r.east, (dl - box.longitude_half_width) / constants::deg);
        r.lat = std::max(r.lat, (std::abs(s[2]) - box.latitude_half_width) / constants::deg);
      }
      const Vec6d xc = drift.states.back();
      const Vec6d& xt = cycles[k + 1].target;
      EopArc a;
      if (method == "shooting") {
        a = solve_eop_shooting(m, tc, arc, xc, xt, mass);
        EXPECT_TRUE(a.converged) << k;
      } else {
        try {
          Vec6d l;
          if (method == "da_stm") l = eop_costate_da_stm(m, autonomous, tc, xc, xt);
          else l = eop_costate_from_map(build_eop_map(m, tc, arc, xn, method == "order1" ? 1 : 2), xc, xt);
          a = propagate_eop_arc(m, tc, arc, xc, l, xt, mass);
        } catch (const sk::Error& e) {
          // A map far from its expansion point gives costates whose arc burns the whole satellite:
          // the method has failed (the thesis's order 1, §3.4).
          r.failed = "cycle " + std::to_string(k) + ": " + e.what();
          break;
        }
      }
      r.delta_v += a.delta_v;
      r.burnt += a.burnt_mass;
      mass -= a.burnt_mass;
      x = a.final_state;
      ++r.arcs;
    }
    std::printf("%-8s: %d arcs, dv %.3f m/s, M_b %.3f kg, beyond the west edge %.4f deg, east %.4f deg, latitude %.4f deg%s%s\n",
                method.c_str(), r.arcs, r.delta_v, r.burnt, r.west, r.east, r.lat, r.failed.empty() ? "" : "; failed at ",
                r.failed.c_str());
    return r;
  };
  const YearResult shoot = fly("shooting"), o2 = fly("order2"), stm = fly("da_stm"), o1 = fly("order1");
  RecordProperty("shooting_dv", std::to_string(shoot.delta_v));
  RecordProperty("order2_dv", std::to_string(o2.delta_v));
  RecordProperty("da_stm_dv", std::to_string(stm.delta_v));

  // Shooting reaches every target, so its drifts are the designed ones: inside the box (the
  // design's 1-hour sampling of the margin lets a drift graze an edge between samples by < 1e-4°).
  EXPECT_LT(std::max({shoot.west, shoot.east, shoot.lat}), 1e-4);
  // Order 2 "provides the same station keeping as shooting": inside the box to 0.001° (its target
  // error is metres: 2.7 m for a start 0.05° off, docs/notes/da.md), Δv within 5 % of shooting's
  // (Table 3.5: +3.1 %).
  EXPECT_LT(std::max({o2.west, o2.east, o2.lat}), 1e-3);
  EXPECT_NEAR(o2.delta_v / shoot.delta_v, 1.0, 0.05);
  // DA + STM: the cheapest and least accurate that still works: Table 3.5's +4.9 % Δv over shooting
  // and a west-edge excursion of ≈ 0.025°: it must stay within a box-width of the box (< 0.1°),
  // costing at most 10 % more than shooting.
  EXPECT_LT(std::max({stm.west, stm.east, stm.lat}), 0.1);
  EXPECT_NEAR(stm.delta_v / shoot.delta_v, 1.0, 0.10);
  // The three other methods fly the whole year.
  EXPECT_TRUE(shoot.failed.empty() && o2.failed.empty() && stm.failed.empty()) << shoot.failed << o2.failed << stm.failed;
  // Order 1 fails the box (§3.4: more time out than in, r oscillating by ≈ 50 km): well beyond it,
  // or an arc that cannot be flown at all.
  const double o1_excursion = o1.failed.empty() ? std::max({o1.west, o1.east, o1.lat}) : HUGE_VAL;
  EXPECT_GT(o1_excursion, 0.05);
  // The ranking of §3.4: order 1 worst, then DA + STM, then order 2.
  EXPECT_GT(o1_excursion, std::max({stm.west, stm.east, stm.lat}));
}

}  // namespace
