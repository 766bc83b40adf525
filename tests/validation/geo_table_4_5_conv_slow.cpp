// de Bruijn 2017 Table 4.5, row "conv": one year (364 days from 2010-03-01T10:00 UTC) of
// conventional station keeping at 19.2°E (§4.1.2, eqs. 4.1–4.10) with the Table 4.3/4.4 satellite
// and the Fig. 4.3 schedule, North thruster only: ΔV_NS 47.972 m/s, ΔV_EW 3.039 m/s, 26 NS and 104
// EW pulses. The scenario is the embedded default (examples/geo-default.toml) with Table 4.3's e and
// i components read exchanged (geo_table_4_3.hpp says why and what the literal reading gives).
//
// Tolerances and their sources:
// * Pulses: exact (26 / 104) — they follow from the schedule and the minimum on-time.
// * ΔV_NS ±0.05 m/s, the digest's criterion for the one-year NS figures (§8 items 13–14). Table
//   4.3's two-digit i components (±0.05e-4 rad each) alone move the first burn by up to
//   n a · 0.7e-5 = 0.022 m/s. Measured −0.030 m/s.
// * ΔV_EW ±0.02 m/s. The EW cost is mostly the SRP eccentricity circle, π n a (r_nat − r_spp)
//   (eq. 4.63); the thesis does not give P_sun (digest erratum E17): the values in use, 4.54e-6 to
//   4.57e-6 N/m² (we use 4.56e-6, Montenbruck & Gill's), move r_nat by ±0.35 % and the yearly EW
//   cost by ±0.018 m/s. Measured +0.012 m/s.
// * The first cycle costs what the later ones cost (the thesis's "mean initial and final states
//   roughly the same"): first NS burn within 10 % of the median of the other 25 (the literal
//   reading of Table 4.3 is +110 %, the EME2000/GMST reading +210 %); first EW pair within 10 % of
//   the second (pairs vary by ≤ 4 % from one to the next over the year; the literal reading is
//   +1,100 %). Measured +5.4 % and +4 %.
// * The ±0.1° box all year (sampled every 600 s).
#include <gtest/gtest.h>

#include <cstdio>

#include "sk/core/constants.hpp"
#include "sk/sim/closed_loop.hpp"
#include "geo_table_4_3.hpp"

namespace sk {
namespace {

TEST(GeoTable45, ConventionalPlannerOneYearAt19p2East) {
  const sim::RunResults run = sim::run(validation::table_4_3_scenario());
  const sim::SatelliteResults& r = run.satellites.at(0);
  const auto& m = r.metrics;
  const validation::BurnSummary b = validation::burn_summary(r);
  ASSERT_EQ(b.ns.size(), 26u);
  ASSERT_EQ(b.ew_pairs.size(), 52u);
  std::printf("Table 4.5 conv: dV_NS %.3f m/s (thesis 47.972), dV_EW %.3f m/s (thesis 3.039), pulses %d/%d "
              "(26/104), max |lon| %.4f deg, max |lat| %.4f deg; first NS burn %.3f (median of the rest "
              "%.3f), first EW pairs %.4f %.4f (median of the rest %.4f) m/s\n",
              m.dv_ns, m.dv_ew, m.firings_ns, m.firings_ew, m.max_abs_longitude_offset / constants::deg,
              m.max_abs_latitude / constants::deg, b.ns[0], b.median_ns_after_first, b.ew_pairs[0],
              b.ew_pairs[1], b.median_ew_pair_after_first);

  EXPECT_EQ(m.firings_ns, 26);
  EXPECT_EQ(m.firings_ew, 104);
  EXPECT_EQ(m.firings_dropped, 0);
  EXPECT_NEAR(m.dv_ns, 47.972, 0.05);
  EXPECT_NEAR(m.dv_ew, 3.039, 0.02);
  EXPECT_NEAR(b.ns[0] / b.median_ns_after_first, 1.0, 0.10);
  EXPECT_NEAR(b.ew_pairs[0] / b.ew_pairs[1], 1.0, 0.10);

  // The box all year: no sample outside it (the maxima of the same samples would say no more).
  EXPECT_EQ(m.time_outside_box, 0.0);
  std::printf("max |lon| %.4f° max |lat| %.4f°\n", m.max_abs_longitude_offset / constants::deg,
              m.max_abs_latitude / constants::deg);
}

}  // namespace
}  // namespace sk
