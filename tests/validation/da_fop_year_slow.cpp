// Carcano 2022 Table 4.4: the year of fuel-optimal arcs against the energy-optimal ones, cycle by
// cycle. The cycles are ours (Alg. 3.1 from 2023-01-01, sk/geo/da_targets.hpp: 13 complete cycles
// against the thesis's 14, see validation_da_table_3_2_slow); each arc is flown by EOP shooting and
// by the FOP (sigmoid continuation from the EOP costates, then the hard bang-bang shoot), with the
// running mass, T_max = 0.33 N (Table 4.1). The year's saving is compared with Table 4.4's 12.3 %;
// per cycle the saving is set by T_max against that cycle's EOP peak (tests/unit/geo/test_da_fop.cpp),
// and our peaks (0.14–0.36 N) spread wider than the thesis's, so per cycle we assert the relation
// (saving falls as the EOP peak rises) rather than Table 4.4's 9.8–16.3 % range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sk/core/constants.hpp"
#include "sk/geo/da_fuel_optimal.hpp"
#include "sk/geo/da_model.hpp"
#include "sk/geo/da_shooting.hpp"
#include "sk/geo/da_targets.hpp"

namespace {

using namespace sk;
using namespace sk::geo;

TEST(DaFopYear, Table4_4) {
  const Epoch t0 = Epoch::from_calendar(2023, 1, 1);
  const SeedModel m = make_seed_model(SeedModelParameters{}, t0);
  const SeedBox box;
  const double year = 365.0 * 86400.0 / m.time_unit();
  const double arc = 86400.0;
  const auto cycles = design_cycles(m, box, 0.0, year, arc, analytic_target(m, box, 1.0));
  struct Leg {
    double tc;
    Vec6d xc, target;
  };
  std::vector<Leg> legs;
  for (std::size_t k = 0; k + 1 < cycles.size(); ++k) {
    const auto& c = cycles[k];
    const double tc = c.start + c.free_drift / m.time_unit();
    if (tc + arc / m.time_unit() > year) break;
    legs.push_back({tc, seed_free_drift(m, c.start, c.free_drift / m.time_unit(), c.target,
                                        step_count(c.free_drift, 3600.0)),
                    cycles[k + 1].target});
  }
  ASSERT_GE(legs.size(), 12u);
  // EOP, running mass.
  std::vector<EopArc> eop;
  double mass = 3000.0, peak = 0.0;
  for (const Leg& l : legs) {
    eop.push_back(solve_eop_shooting(m, l.tc, arc, l.xc, l.target, mass));
    ASSERT_TRUE(eop.back().converged);
    mass -= eop.back().burnt_mass;
    peak = std::max(peak, eop.back().peak_thrust);
  }
  {
    const double thrust = 0.33;
    FopSettings s;
    s.thrust = thrust;
    double fop_mass = 3000.0, eop_dv = 0.0, fop_dv = 0.0, eop_mb = 0.0, fop_mb = 0.0;
    double worst_saving = 1.0, best_saving = 0.0;
    std::vector<double> savings, peaks;
    std::printf("T_max = %.4f N (EOP peak of the year %.4f N)\n", thrust, peak);
    for (std::size_t k = 0; k < legs.size(); ++k) {
      const FopArc f = solve_fop(m, legs[k].tc, arc, legs[k].xc, legs[k].target, fop_mass, eop[k].costate0, s);
      ASSERT_TRUE(f.converged) << "cycle " << k + 1;
      EXPECT_LT(std::abs(f.final_mass_costate), 1e-12);
      const double saving = 1.0 - f.delta_v / eop[k].delta_v;
      std::printf("cycle %2zu: FOP M_b %.6f kg dv %.6f m/s | EOP M_b %.6f kg dv %.6f m/s peak %.4f N | saving %5.2f %%, "
                  "%zu switches\n",
                  k + 1, f.burnt_mass, f.delta_v, eop[k].burnt_mass, eop[k].delta_v, eop[k].peak_thrust,
                  100.0 * saving, f.switches.size());
      fop_mass -= f.burnt_mass;
      fop_dv += f.delta_v;
      fop_mb += f.burnt_mass;
      eop_dv += eop[k].delta_v;
      eop_mb += eop[k].burnt_mass;
      savings.push_back(saving);
      peaks.push_back(eop[k].peak_thrust);
      worst_saving = std::min(worst_saving, saving);
      best_saving = std::max(best_saving, saving);
      // The FOP minimises the propellant: never more than the EOP's (which is admissible whenever its
      // peak is below T_max).
      if (eop[k].peak_thrust < thrust) {
        EXPECT_GT(saving, 0.0) << "cycle " << k + 1;
      }
    }
    const double saving = 1.0 - fop_dv / eop_dv;
    std::printf("year (%zu arcs): FOP %.3f m/s %.4f kg, EOP %.3f m/s %.4f kg, saving %.2f %% (per cycle %.1f-%.1f %%); "
                "Table 4.4: 60.846 / 4.8927 vs 69.404 / 5.5858, 12.3 %% (9.8-16.3 %%)\n",
                legs.size(), fop_dv, fop_mb, eop_dv, eop_mb, 100.0 * saving, 100.0 * worst_saving,
                100.0 * best_saving);
    RecordProperty("saving", std::to_string(saving));
    // The year within "a few per cent" of Table 4.4 (digest §9; 3 points of the 12.3 %), and the FOP
    // below the EOP in Δv and in propellant.
    EXPECT_NEAR(saving, 0.123, 0.03);
    EXPECT_LT(fop_mb, eop_mb);
    // Per cycle: the correlation of the saving with the EOP peak is strongly negative (measured −0.96).
    const double n = static_cast<double>(savings.size());
    double ms = 0.0, mp = 0.0;
    for (std::size_t k = 0; k < savings.size(); ++k) {
      ms += savings[k] / n;
      mp += peaks[k] / n;
    }
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (std::size_t k = 0; k < savings.size(); ++k) {
      sxy += (savings[k] - ms) * (peaks[k] - mp);
      sxx += (peaks[k] - mp) * (peaks[k] - mp);
      syy += (savings[k] - ms) * (savings[k] - ms);
    }
    const double corr = sxy / std::sqrt(sxx * syy);
    std::printf("correlation of the per-cycle saving with the EOP peak: %.3f\n", corr);
    EXPECT_LT(corr, -0.8);
  }
}

}  // namespace
