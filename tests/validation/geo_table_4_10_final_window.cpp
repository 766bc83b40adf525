// The final |ΔL| window of our de Bruijn 2017 Table 4.10 scenarios, tested as a hypothesis.
//
// Our SSREF example (examples/geo-convex-ref.toml) adds a final |mean ΔL| window of a quarter of the
// path window, which the thesis's Table 4.10 runs did not have; without it SSREF costs +2.9 % here.
// Hypothesis (docs/models.md): CLP's simplex returns a vertex of the optimal face whose final ΔL sits
// on the path window's edge drifting outwards, while the thesis's MOSEK returns an interior point,
// so the thesis needed no final window. If so, the interior-point solution
// ([strategy.convex] lp_method = "barrier_no_crossover") without the window costs what the simplex
// costs with it: its east–west excess over the windowed run is ≈ 0, where the simplex's excess
// without the window is the full penalty.
//
// The comparison is error-free (perfect OD, no thrust or SRP errors: a deterministic run in which
// the three plans differ only by the LP's method and the final window), over 13 weekly cycles (a
// quarter from 1 March 2010). North–south is the same in all three (asserted to 1 mm/s: the
// window concerns ΔL only).
//
// What was found (docs/models.md, "Final |ΔL| window"): the hypothesis is refuted. The interior
// point removes 26 % of the excess over the quarter (EW 0.912 against 0.941 without the window
// and 0.830 with it) and 8 % over the year (3.608 / 3.657 / 3.045 m/s); with the errors of Table 4.8
// (run 0) it costs more than the simplex (53.50 against 52.56 m/s; with the window 51.72). Asserted:
// the interior point leaves more than half of the excess (the hypothesis predicts none of it: any
// ratio above one half refutes it), and it is a different plan (the LP option is in effect: its
// east–west cost differs from the simplex's by more than 1 mm/s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sk/io/scenario.hpp"
#include "sk/sim/closed_loop.hpp"

namespace sk {
namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

sim::StationKeepingMetrics quarter(bool final_window, const char* lp_method) {
  std::ifstream in(std::string(SK_SOURCE_DIR) + "/examples/geo-convex-ref.toml");
  std::ostringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  t = replaced(t, "duration_days = 364", "duration_days = 91");
  t = replaced(t, "thrust_magnitude_sigma = 0.0167", "thrust_magnitude_sigma = 0.0");
  t = replaced(t, "thrust_direction_sigma_deg = 0.5", "thrust_direction_sigma_deg = 0.0");
  t = replaced(t, "srp_scale_bound = 0.15", "srp_scale_bound = 0.0");
  t = replaced(t, "model = \"covariance\"", "model = \"perfect\"");
  if (!final_window) {
    t = replaced(t, "final_dl = \"window\"", "final_dl = \"free\"");
    t = replaced(t, "final_dl_tolerance_rad = 1.0e-4", "");
  }
  t = replaced(t, "[strategy.convex]\n", std::string("[strategy.convex]\nlp_method = \"") + lp_method + "\"\n");
  const sim::Scenario scenario = io::parse_scenario(t, "geo-convex-ref (quarter, error-free)");
  const sim::RunResults run = sim::run(scenario, sim::RunOptions{});
  const sim::StationKeepingMetrics& m = run.satellites.at(0).metrics;
  std::printf("final window %-3s %-21s ΔV %.3f (NS %.3f EW %.3f) m/s, %d firings, max lon %.4f°\n",
              final_window ? "yes" : "no", lp_method, m.dv_total, m.dv_ns, m.dv_ew, m.firings_total,
              m.max_abs_longitude_offset / 0.017453292519943295);
  return m;
}

TEST(GeoTable4_10FinalWindow, InteriorPointDoesNotReplaceTheWindow) {
  const sim::StationKeepingMetrics windowed = quarter(true, "dual_simplex");
  const sim::StationKeepingMetrics vertex = quarter(false, "dual_simplex");
  const sim::StationKeepingMetrics interior = quarter(false, "barrier_no_crossover");
  EXPECT_NEAR(vertex.dv_ns, windowed.dv_ns, 1e-3);
  EXPECT_NEAR(interior.dv_ns, windowed.dv_ns, 1e-3);
  const double excess_vertex = vertex.dv_ew - windowed.dv_ew;
  const double excess_interior = interior.dv_ew - windowed.dv_ew;
  std::printf("east-west excess without the final window: simplex %.3f m/s, interior point %.3f m/s (%.0f %%)\n",
              excess_vertex, excess_interior, 100.0 * excess_interior / excess_vertex);
  EXPECT_GT(excess_vertex, 0.0);  // the window pays for itself (+0.11 m/s over the quarter)
  EXPECT_GT(std::abs(interior.dv_ew - vertex.dv_ew), 1e-3);  // the LP option changes the plans
  EXPECT_GT(excess_interior, 0.5 * excess_vertex);           // the hypothesis predicts ≈ 0
}

}  // namespace
}  // namespace sk
