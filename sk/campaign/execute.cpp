#include "sk/campaign/execute.hpp"

#include <time.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <thread>

#include "sk/core/error.hpp"
#include "sk/io/results.hpp"
#include "sk/sim/closed_loop.hpp"

namespace sk::campaign {

namespace {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return std::to_string(t / 3600) + "h" + (t % 3600 / 60 < 10 ? "0" : "") + std::to_string(t % 3600 / 60) + "m";
  if (t >= 60) return std::to_string(t / 60) + "m" + (t % 60 < 10 ? "0" : "") + std::to_string(t % 60) + "s";
  return std::to_string(t) + "s";
}

}  // namespace

std::string case_directory_name(std::uint64_t k) {
  std::string digits = std::to_string(k);
  if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
  return "case-" + digits;
}

CaseOutcome run_case(const Campaign& campaign, const CampaignCase& k, sim::Scenario* scenario_out,
                     const std::string& keep_directory) {
  CaseOutcome out;
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_seconds();
  try {
    sim::Scenario scenario = case_scenario(campaign, k);
    sim::RunOptions options;
    options.run = k.run;
    sim::RunResults r = sim::run(scenario, options);
    if (!keep_directory.empty()) {
      try {
        io::write_results(r, (std::filesystem::path(keep_directory) / case_directory_name(k.index)).string());
      } catch (const std::exception& e) {
        throw Error(std::string("its results could not be written (--keep-ephemeris): ") + e.what());
      }
    }
    for (auto& s : r.satellites) std::vector<sim::EphemerisSample>().swap(s.ephemeris);
    out.results = std::move(r);
    if (scenario_out) *scenario_out = std::move(scenario);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  out.cpu_time = thread_cpu_seconds() - cpu0;
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

std::uint64_t run_cases(const Campaign& campaign, const std::vector<std::uint64_t>& cases, Store& store,
                        const ExecutionOptions& options) {
  const unsigned jobs = std::max(1u, std::min<unsigned>(options.jobs, static_cast<unsigned>(std::max<std::size_t>(1, cases.size()))));
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  ExecutionProgress progress;
  progress.total = cases.size();
  double wall_sum = 0.0;
  std::exception_ptr fault;  // a store failure stops every thread
  const auto start = std::chrono::steady_clock::now();
  auto work = [&](unsigned thread) {
    for (;;) {
      {
        const std::lock_guard<std::mutex> g(lock);
        if (fault) return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= cases.size()) return;
      const CampaignCase c = campaign.expand(cases[i]);
      sim::Scenario scenario;
      CaseOutcome outcome = run_case(campaign, c, &scenario, options.keep_directory);
      if (!outcome.results) {
        try {
          scenario = case_scenario(campaign, c);  // for the seed column; checked before the campaign
        } catch (const std::exception&) {
        }
      }
      outcome.worker = "thread " + std::to_string(thread);
      const std::lock_guard<std::mutex> g(lock);
      if (fault) return;
      try {
        store.write(c, scenario, outcome);
      } catch (...) {
        fault = std::current_exception();
        return;
      }
      ++progress.done;
      if (!outcome.results) ++progress.failed;
      wall_sum += outcome.wall_time;
      progress.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress.eta = wall_sum / static_cast<double>(progress.done) * static_cast<double>(progress.total - progress.done) /
                     static_cast<double>(jobs);
      if (options.progress) options.progress(progress);
    }
  };
  if (jobs == 1) {
    work(1);
  } else {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < jobs; ++t) pool.emplace_back(work, t + 1);
    for (auto& t : pool) t.join();
  }
  if (fault) std::rethrow_exception(fault);
  return progress.failed;
}

std::string progress_line(const ExecutionProgress& p) {
  std::string s = "[campaign] " + std::to_string(p.done) + "/" + std::to_string(p.total) + " cases";
  if (p.failed) s += ", " + std::to_string(p.failed) + " failed";
  s += ", " + duration_text(p.elapsed) + " elapsed";
  if (p.done < p.total) s += ", ETA " + duration_text(p.eta);
  return s;
}

}  // namespace sk::campaign
