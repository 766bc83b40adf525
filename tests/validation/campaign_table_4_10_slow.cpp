// de Bruijn 2017 Table 4.10 as campaigns (issue #19): examples/campaigns/table-4-10-ss{ref,a,b}.toml
// run through the campaign machinery (read_campaign, the thread pool on 2 threads, the SQLite
// store, summarize) and the statistics compared with the thesis's (mean / max of 10 runs of 52
// 7-day cycles): ΔV 51.23 / 51.43, 68.18 / 68.23, 68.05 / 68.11 m/s; firings 211 / 214,
// 1240 / 1245, 1129 / 1136; max longitude deviation 0.080 / 0.046 / 0.040°; max latitude
// 0.041 / 0.032 / 0.032°.
//
// The comparisons and their tolerances are those of tests/validation/geo_table_4_10_slow.cpp,
// which runs the same 30 runs with sim::run in a loop; its header gives each tolerance's source.
// In short: the SRP error is one factor 1 + δ per run here, so the ΔV compared with the thesis's
// mean is the intercept at δ = 0 of the least-squares line of ΔV on δ over the 10 runs (δ is the
// store's srp_scale − 1), within the thesis's max − mean plus the documented north–south drift
// difference (0.13 m/s on REF, 0.13 / cos 45° on the canted layouts); SSREF firings within the
// thesis's spread plus three standard errors of our mean; SSA firings near the thesis's own
// expectation of 1,248; SSB below SSA (it fires 9 % more than the thesis, open, docs/models.md);
// the maximum latitude over all runs within 5 %, the maximum longitude not above the thesis's.
// Cost: 30 one-year convex runs, ≈ 2 s CPU each (≈ 60 s CPU).
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sk/campaign/campaign.hpp"
#include "sk/campaign/execute.hpp"
#include "sk/campaign/store.hpp"
#include "sk/campaign/summarize.hpp"

namespace sk::campaign {
namespace {

struct Thesis {
  const char* name;
  double mean_dv, max_dv, mean_firings, max_firings, max_lon, max_lat;
};

struct Measured {
  double intercept = 0, mean_firings = 0, firings_standard_error = 0, max_lon = 0, max_lat = 0;
  std::size_t runs = 0;
};

const FigureStatistics& figure(const CampaignStatistics& s, const std::string& name) {
  for (const auto& r : s.rows)
    if (r.figure == name) return r;
  throw std::runtime_error("no figure " + name);
}

Measured run_campaign(const Thesis& t) {
  const Campaign c = read_campaign(std::string(SK_SOURCE_DIR) + "/examples/campaigns/table-4-10-" + t.name + ".toml");
  EXPECT_EQ(c.cases(), 10u);
  const std::filesystem::path db =
      std::filesystem::temp_directory_path() / ("sk-campaign-4-10-" + std::string(t.name) + ".sqlite");
  std::filesystem::remove(db);
  std::vector<std::uint64_t> all;
  for (std::uint64_t k = 0; k < c.cases(); ++k) all.push_back(k);
  {
    Store store(db.string(), Store::Mode::create, &c);
    EXPECT_EQ(run_cases(c, all, store, {2, {}, {}}), 0u);
  }
  const CampaignStatistics st = summarize(db.string());
  Measured m;
  m.runs = figure(st, "dv_total_mps").count;
  const FigureStatistics& firings = figure(st, "firings_total");
  m.mean_firings = firings.mean;
  m.firings_standard_error = firings.std_dev / std::sqrt(static_cast<double>(firings.count));
  m.max_lon = figure(st, "max_abs_longitude_offset_deg").max;
  m.max_lat = figure(st, "max_abs_latitude_deg").max;
  // ΔV on δ = srp_scale − 1, least squares, from the store's rows.
  sqlite3* h = nullptr;
  sqlite3_open_v2(db.string().c_str(), &h, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(h, "SELECT srp_scale - 1.0, dv_total_mps FROM satellite_summary ORDER BY case_index", -1, &s, nullptr);
  std::vector<double> d, v;
  while (sqlite3_step(s) == SQLITE_ROW) d.push_back(sqlite3_column_double(s, 0)), v.push_back(sqlite3_column_double(s, 1));
  sqlite3_finalize(s);
  sqlite3_close(h);
  const double n = static_cast<double>(d.size());
  double md = 0, mv = 0, sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < d.size(); ++i) md += d[i] / n, mv += v[i] / n;
  for (std::size_t i = 0; i < d.size(); ++i) sxy += (d[i] - md) * (v[i] - mv), sxx += (d[i] - md) * (d[i] - md);
  m.intercept = mv - sxy / sxx * md;
  std::printf("%s: %zu runs, mean ΔV %.3f m/s (max %.3f), at δ = 0 %.3f (thesis mean %.2f); firings mean %.1f ± %.1f "
              "(thesis %.0f); max lon %.4f° (thesis %.3f), max lat %.4f° (thesis %.3f)\n",
              t.name, m.runs, figure(st, "dv_total_mps").mean, figure(st, "dv_total_mps").max, m.intercept, t.mean_dv,
              m.mean_firings, m.firings_standard_error, t.mean_firings, m.max_lon, t.max_lon, m.max_lat, t.max_lat);
  std::filesystem::remove(db);
  return m;
}

constexpr double ns_drift_allowance_ref = 0.13;
constexpr double ns_drift_allowance_canted = 0.13 / 0.70710678118654752;

TEST(CampaignTable4_10, SSREF) {
  const Thesis t{"ssref", 51.23, 51.43, 211, 214, 0.080, 0.041};
  const Measured m = run_campaign(t);
  EXPECT_EQ(m.runs, 10u);
  EXPECT_NEAR(m.intercept, t.mean_dv, t.max_dv - t.mean_dv + ns_drift_allowance_ref);
  EXPECT_NEAR(m.mean_firings, t.mean_firings, t.max_firings - t.mean_firings + 3.0 * m.firings_standard_error);
  EXPECT_NEAR(m.max_lat, t.max_lat, 0.05 * t.max_lat);
  EXPECT_LE(m.max_lon, t.max_lon + 0.0005);
}

TEST(CampaignTable4_10, SSAandSSB) {
  const Thesis a{"ssa", 68.18, 68.23, 1240, 1245, 0.046, 0.032};
  const Thesis b{"ssb", 68.05, 68.11, 1129, 1136, 0.040, 0.032};
  const Measured ma = run_campaign(a), mb = run_campaign(b);
  for (const auto& [t, m] : {std::pair{a, ma}, std::pair{b, mb}}) {
    EXPECT_NEAR(m.intercept, t.mean_dv, t.max_dv - t.mean_dv + ns_drift_allowance_canted) << t.name;
    EXPECT_NEAR(m.max_lat, t.max_lat, 0.05 * t.max_lat) << t.name;
    EXPECT_LE(m.max_lon, t.max_lon + 0.0005) << t.name;
  }
  EXPECT_NEAR(ma.intercept - mb.intercept, a.mean_dv - b.mean_dv, (a.max_dv - a.mean_dv) + (b.max_dv - b.mean_dv));
  constexpr double expected_firings = 4.0 * 364.0 * 6.0 / 7.0;  // 1,248
  EXPECT_NEAR(ma.mean_firings, expected_firings, std::abs(a.mean_firings - expected_firings) + (a.max_firings - a.mean_firings));
  EXPECT_LT(mb.mean_firings, 1248.0);
  EXPECT_LT(mb.mean_firings, ma.mean_firings);
}

}  // namespace
}  // namespace sk::campaign
