// Running campaigns (sk/campaign/execute.hpp, store.hpp): sim::run called from two threads at once
// gives, bit for bit, what it gives called twice in turn (the shared caches and static state of the
// force models, ERFA and the planners are safe); a campaign run on two threads, on one thread, and
// interrupted then resumed fills identical tables (timings excepted); and case k rerun alone gives
// the database's figures. The cases are 28-day runs of the embedded default scenario with the OD
// error draws of de Bruijn 2017 Table 2.5 (≈ 0.5 s CPU each).
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <thread>

#include "sk/campaign/execute.hpp"
#include "sk/campaign/store.hpp"
#include "sk/campaign/summarize.hpp"
#include "sk/core/error.hpp"
#include "sk/io/results.hpp"
#include "sk/sim/closed_loop.hpp"

namespace sk::campaign {
namespace {

namespace fs = std::filesystem;

const char* const campaign_text = R"(
name = "unit"
runs = 2
[sweep]
"slot.longitude_deg" = [19.2, 60.0]
[[case]]
"time.duration_days" = 28
"orbit_determination.model" = "covariance"
)";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sk-campaign-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  return p;
}

// Every row of every table but timings, in key order, as text (doubles as %.17g).
std::string tables(const std::string& db) {
  sqlite3* h = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::string out;
  for (const char* q : {"SELECT * FROM campaign ORDER BY key", "SELECT * FROM parameters ORDER BY 1, 2",
                        "SELECT * FROM cases ORDER BY 1", "SELECT * FROM satellite_summary ORDER BY 1, 2",
                        "SELECT * FROM burns ORDER BY 1, 2, 3", "SELECT * FROM cycles ORDER BY 1, 2, 3",
                        "SELECT * FROM pairs ORDER BY 1, 2, 3"}) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(h, q, -1, &s, nullptr), SQLITE_OK);
    while (sqlite3_step(s) == SQLITE_ROW) {
      for (int i = 0; i < sqlite3_column_count(s); ++i) {
        char buf[40];
        if (sqlite3_column_type(s, i) == SQLITE_FLOAT) {
          std::snprintf(buf, sizeof buf, "%.17g", sqlite3_column_double(s, i));
          out += buf;
        } else {
          const unsigned char* t = sqlite3_column_text(s, i);
          out += t ? reinterpret_cast<const char*>(t) : "NULL";
        }
        out += '|';
      }
      out += '\n';
    }
    sqlite3_finalize(s);
  }
  sqlite3_close(h);
  return out;
}

std::string comparable(sim::RunResults r) {
  r.wall_time = 0.0;
  return io::summary_json(r) + io::maneuvers_csv(r) + io::timeline_csv(r);
}

TEST(CampaignExecution, ConcurrentRunsEqualSerialRunsBitForBit) {
  const Campaign c = parse_campaign(campaign_text, "unit.toml", "");
  const sim::Scenario a = case_scenario(c, c.expand(0)), b = case_scenario(c, c.expand(3));
  sim::RunOptions oa, ob;
  oa.run = 0;
  ob.run = 1;
  const std::string serial_a = comparable(sim::run(a, oa)), serial_b = comparable(sim::run(b, ob));
  std::string parallel_a, parallel_b;
  std::thread t1([&] { parallel_a = comparable(sim::run(a, oa)); });
  std::thread t2([&] { parallel_b = comparable(sim::run(b, ob)); });
  t1.join();
  t2.join();
  EXPECT_EQ(parallel_a, serial_a);
  EXPECT_EQ(parallel_b, serial_b);
  EXPECT_NE(serial_a, serial_b);  // different slots and OD draws: the comparison can fail
}

TEST(CampaignExecution, ThreadedSerialAndResumedCampaignsFillIdenticalTables) {
  const Campaign c = parse_campaign(campaign_text, "unit.toml", "");
  ASSERT_EQ(c.cases(), 4u);
  const fs::path dir = scratch("tables");
  fs::create_directories(dir);
  std::vector<std::uint64_t> all{0, 1, 2, 3};
  {
    Store s((dir / "serial.sqlite").string(), Store::Mode::create, &c);
    EXPECT_EQ(run_cases(c, all, s, {1, {}, {}}), 0u);
  }
  {
    Store s((dir / "threaded.sqlite").string(), Store::Mode::create, &c);
    EXPECT_EQ(run_cases(c, all, s, {2, {}, {}}), 0u);
  }
  {
    // An interrupted campaign: cases 2 and 0 finished, then the process stopped.
    Store s((dir / "resumed.sqlite").string(), Store::Mode::create, &c);
    run_cases(c, {2, 0}, s, {2, {}, {}});
  }
  {
    Store s((dir / "resumed.sqlite").string(), Store::Mode::resume, &c);
    const std::set<std::uint64_t> done = s.finished_cases();
    EXPECT_EQ(done, (std::set<std::uint64_t>{0, 2}));
    std::vector<std::uint64_t> rest;
    for (std::uint64_t k : all)
      if (!done.count(k)) rest.push_back(k);
    run_cases(c, rest, s, {2, {}, {}});
  }
  const std::string serial = tables((dir / "serial.sqlite").string());
  EXPECT_GT(serial.size(), 1000u);
  EXPECT_EQ(tables((dir / "threaded.sqlite").string()), serial);
  EXPECT_EQ(tables((dir / "resumed.sqlite").string()), serial);

  // Case 3 alone (as `campaign --case 3`) gives the database's figures bit for bit.
  const CampaignCase k = c.expand(3);
  sim::RunOptions o;
  o.run = k.run;
  const sim::RunResults r = sim::run(case_scenario(c, k), o);
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open_v2((dir / "serial.sqlite").string().c_str(), &h, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(h, "SELECT dv_total_mps, firings_total FROM satellite_summary WHERE case_index = 3", -1,
                               &s, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_double(s, 0), r.satellites.at(0).metrics.dv_total);
  EXPECT_EQ(sqlite3_column_int(s, 1), r.satellites.at(0).metrics.firings_total);
  sqlite3_finalize(s);
  sqlite3_close(h);

  // The statistics: 2 parameter cases of 2 runs, the slot marginals; mean and max from the rows.
  const CampaignStatistics st = summarize((dir / "serial.sqlite").string());
  EXPECT_EQ(st.finished, 4u);
  ASSERT_FALSE(st.rows.empty());
  EXPECT_EQ(st.rows.front().count, 2u);
  EXPECT_EQ(st.rows.front().figure, "dv_total_mps");

  // Resuming with another campaign is refused.
  const Campaign other = parse_campaign(std::string(campaign_text) + "seed = 9\n", "unit.toml", "");
  try {
    Store s2((dir / "serial.sqlite").string(), Store::Mode::resume, &other);
    ADD_FAILURE() << "resumed another campaign's database";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("belongs to another campaign"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Store((dir / "serial.sqlite").string(), Store::Mode::create, &c), InputError);
  fs::remove_all(dir);
}

// --keep-ephemeris: each case's full results (what `stationkeep run` writes) in cases/case-NNNNNN,
// hourly ephemeris samples over the whole span, one maneuvers.csv row per burn of the store, and
// the store's tables unchanged by keeping them; an unwritable location fails the case, not the run.
TEST(CampaignExecution, KeptResultsCoverTheRunAndAgreeWithTheStore) {
  const Campaign c = parse_campaign("runs = 2\n[[case]]\n\"time.duration_days\" = 14\n", "unit.toml", "");
  const fs::path dir = scratch("keep");
  fs::create_directories(dir);
  const std::vector<std::uint64_t> all{0, 1};
  {
    Store plain((dir / "plain.sqlite").string(), Store::Mode::create, &c);
    EXPECT_EQ(run_cases(c, all, plain, {2, {}, {}}), 0u);
    Store kept((dir / "kept.sqlite").string(), Store::Mode::create, &c);
    EXPECT_EQ(run_cases(c, all, kept, {2, {}, (dir / "cases").string()}), 0u);
  }
  EXPECT_EQ(tables((dir / "kept.sqlite").string()), tables((dir / "plain.sqlite").string()));
  for (std::uint64_t k : all) {
    const fs::path cd = dir / "cases" / case_directory_name(k);
    ASSERT_TRUE(fs::exists(cd / "ephemeris.oem")) << cd;
    std::ifstream oem(cd / "ephemeris.oem");
    std::string line;
    int samples = 0;
    while (std::getline(oem, line))
      if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0]))) ++samples;
    EXPECT_EQ(samples, 14 * 24 + 1) << "hourly samples over 14 days, both ends";
    std::ifstream csv(cd / "maneuvers.csv");
    int rows = -1;  // the header
    while (std::getline(csv, line)) ++rows;
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open_v2((dir / "kept.sqlite").string().c_str(), &h, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_stmt* s = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(h, ("SELECT COUNT(*) FROM burns WHERE case_index = " + std::to_string(k)).c_str(), -1,
                                 &s, nullptr),
              SQLITE_OK);
    ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
    EXPECT_EQ(rows, sqlite3_column_int(s, 0));
    EXPECT_GT(rows, 0);
    sqlite3_finalize(s);
    sqlite3_close(h);
  }
  EXPECT_EQ(case_directory_name(123456789), "case-123456789");
  // The keep location is a file: the case fails with the reason, the campaign goes on.
  std::ofstream(dir / "a-file") << "x";
  const CaseOutcome bad = run_case(c, c.expand(0), nullptr, (dir / "a-file").string());
  EXPECT_FALSE(bad.results.has_value());
  EXPECT_NE(bad.error.find("its results could not be written (--keep-ephemeris)"), std::string::npos) << bad.error;
  fs::remove_all(dir);
}

TEST(CampaignStore, DamagedOrForeignFilesAreRefused) {
  const fs::path dir = scratch("damaged");
  fs::create_directories(dir);
  const Campaign c = parse_campaign("runs = 1\n", "unit.toml", "");
  {
    std::ofstream(dir / "garbage.sqlite") << "this is not a database, just text that goes on for a while";
    try {
      Store s((dir / "garbage.sqlite").string(), Store::Mode::resume, &c);
      ADD_FAILURE();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("garbage.sqlite: not a usable campaign database (SQLite: file is not a database)"),
                std::string::npos)
          << e.what();
    }
  }
  {
    // A database, but not a campaign's.
    sqlite3* h = nullptr;
    sqlite3_open((dir / "foreign.sqlite").string().c_str(), &h);
    sqlite3_exec(h, "CREATE TABLE t (x); INSERT INTO t VALUES (1);", nullptr, nullptr, nullptr);
    sqlite3_close(h);
    try {
      summarize((dir / "foreign.sqlite").string());
      ADD_FAILURE();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not a stationkeep campaign database"), std::string::npos) << e.what();
    }
  }
  {
    // A campaign database truncated to its first page (a copy cut short).
    { Store s((dir / "whole.sqlite").string(), Store::Mode::create, &c); }
    std::ifstream in(dir / "whole.sqlite", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 4096u);
    std::ofstream(dir / "cut.sqlite", std::ios::binary) << bytes.substr(0, 4096);
    EXPECT_THROW(Store((dir / "cut.sqlite").string(), Store::Mode::resume, &c), InputError);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sk::campaign
