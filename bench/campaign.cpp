// Campaign throughput (issue #19): the 10-run Table 4.10 SSREF campaign of de Bruijn 2017
// (examples/campaigns/table-4-10-ssref.toml, ten one-year convex runs) run serially (one thread)
// and on the thread pool (--jobs 2), each into a fresh SQLite store. Wall time is the figure
// (UseRealTime); the target is threaded ≤ 0.55 × serial on the 2-core machine, which only
// an unloaded machine can show (record /proc/loadavg with the figures, docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sk/campaign/campaign.hpp"
#include "sk/campaign/execute.hpp"
#include "sk/campaign/store.hpp"
#include "sk/sim/scenario.hpp"

namespace {

void run_campaign(benchmark::State& state) {
  const auto jobs = static_cast<unsigned>(state.range(0));
  const sk::campaign::Campaign c =
      sk::campaign::read_campaign(std::string(SK_SOURCE_DIR) + "/examples/campaigns/table-4-10-ssref.toml");
  std::vector<std::uint64_t> all;
  for (std::uint64_t k = 0; k < c.cases(); ++k) all.push_back(k);
  const std::filesystem::path db = std::filesystem::temp_directory_path() / "sk-bench-campaign.sqlite";
  for (auto _ : state) {
    std::filesystem::remove(db);
    sk::campaign::Store store(db.string(), sk::campaign::Store::Mode::create, &c);
    benchmark::DoNotOptimize(sk::campaign::run_cases(c, all, store, {jobs, {}, {}}));
  }
  std::filesystem::remove(db);
  state.counters["cases"] = static_cast<double>(c.cases());
}
BENCHMARK(run_campaign)->Name("CampaignTable4_10_SSREF/jobs")->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

// The coordinator's cost per case on the results store: one SSREF year's outcome (≈ 215 burns,
// 52 cycles, 8,736 hourly timeline samples) written as one SQLite transaction, into a store on
// the temporary directory's disk (the scaling estimate of docs/PERFORMANCE.md uses this figure).
void store_write(benchmark::State& state) {
  const sk::campaign::Campaign c =
      sk::campaign::read_campaign(std::string(SK_SOURCE_DIR) + "/examples/campaigns/table-4-10-ssref.toml");
  sk::sim::Scenario scenario;
  const sk::campaign::CaseOutcome outcome = sk::campaign::run_case(c, c.expand(0), &scenario);
  const std::filesystem::path db = std::filesystem::temp_directory_path() / "sk-bench-store.sqlite";
  std::filesystem::remove(db);
  {
    sk::campaign::Store store(db.string(), sk::campaign::Store::Mode::create, &c);
    std::uint64_t k = 0;
    for (auto _ : state) {
      sk::campaign::CampaignCase cc = c.expand(0);
      cc.index = k++;  // a fresh key each time
      store.write(cc, scenario, outcome);
    }
    state.counters["burns"] = static_cast<double>(outcome.results->satellites.at(0).burns.size());
  }
  std::filesystem::remove(db);
}
BENCHMARK(store_write)->Name("CampaignStoreWrite/SSREF_year")->Unit(benchmark::kMillisecond);

}  // namespace
