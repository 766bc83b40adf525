#include "sk/campaign/summarize.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "sk/campaign/store.hpp"
#include "sk/core/error.hpp"
#include "sk/core/output_text.hpp"

namespace sk::campaign {

namespace {

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

FigureStatistics statistics(std::vector<double> v) {
  FigureStatistics f;
  f.count = v.size();
  if (v.empty()) return f;
  double sum = 0;
  for (double x : v) sum += x;
  f.mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - f.mean) * (x - f.mean);
  f.std_dev = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  f.median = percentile(v, 50);
  f.p90 = percentile(v, 90);
  f.min = v.front();
  f.max = v.back();
  f.values = std::move(v);
  return f;
}

}  // namespace

const std::vector<std::string>& summary_figures() {
  static const std::vector<std::string> f = {"dv_total_mps", "dv_ns_mps", "dv_ew_mps", "firings_total",
                                             "propellant_kg", "max_abs_longitude_offset_deg",
                                             "max_abs_latitude_deg", "time_outside_box_s"};
  return f;
}

double percentile(std::vector<double>& v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * q / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

CampaignStatistics summarize(const std::string& database) {
  Store store(database, Store::Mode::read);
  CampaignStatistics out;
  out.name = store.metadata("name");
  out.cases = std::stoull("0" + store.metadata("cases"));
  sqlite3* db = store.handle();
  auto query = [&](const std::string& sql, auto&& row) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK)
      throw InputError(database, 0, "", std::string("not a campaign database (SQLite: ") + sqlite3_errmsg(db) + ")");
    int rc;
    while ((rc = sqlite3_step(s)) == SQLITE_ROW) row(s);
    sqlite3_finalize(s);
    if (rc != SQLITE_DONE) throw InputError(database, 0, "", std::string("SQLite: ") + sqlite3_errmsg(db));
  };
  auto text = [](sqlite3_stmt* s, int i) {
    const unsigned char* t = sqlite3_column_text(s, i);
    return std::string(t ? reinterpret_cast<const char*>(t) : "");
  };
  query("SELECT status, COUNT(*) FROM cases GROUP BY status", [&](sqlite3_stmt* s) {
    const auto n = static_cast<std::uint64_t>(sqlite3_column_int64(s, 1));
    out.finished += n;
    if (text(s, 0) != "done") out.failed += n;
  });
  query("SELECT case_index, error FROM cases WHERE status <> 'done' ORDER BY case_index", [&](sqlite3_stmt* s) {
    out.failures.emplace_back(static_cast<std::uint64_t>(sqlite3_column_int64(s, 0)), text(s, 1));
  });
  // parameter case → its overrides
  std::map<std::int64_t, std::vector<std::pair<std::string, std::string>>> parameters;
  query("SELECT parameter_case, path, value FROM parameters ORDER BY parameter_case, rowid",
        [&](sqlite3_stmt* s) { parameters[sqlite3_column_int64(s, 0)].emplace_back(text(s, 1), text(s, 2)); });
  // (group, satellite, figure) → values; groups in a stable order.
  std::vector<std::string> group_order;
  std::map<std::string, std::map<std::string, std::map<std::string, std::vector<double>>>> values;
  auto add = [&](const std::string& group, const std::string& sat, const std::string& fig, double v) {
    if (!values.count(group)) group_order.push_back(group);
    values[group][sat][fig].push_back(v);
  };
  std::string columns;
  for (const auto& f : summary_figures()) columns += ", s." + f;
  std::vector<std::string> marginal_order;
  std::map<std::string, std::map<std::string, std::map<std::string, std::vector<double>>>> marginal;
  query("SELECT c.parameter_case, s.satellite" + columns +
            " FROM satellite_summary s JOIN cases c ON c.case_index = s.case_index ORDER BY c.parameter_case, "
            "s.satellite_index, c.run",
        [&](sqlite3_stmt* s) {
          const std::int64_t p = sqlite3_column_int64(s, 0);
          std::string label = "case " + std::to_string(p);
          const auto& pars = parameters[p];
          for (std::size_t i = 0; i < pars.size(); ++i) label += (i ? ", " : ": ") + pars[i].first + " = " + pars[i].second;
          const std::string sat = text(s, 1);
          for (std::size_t f = 0; f < summary_figures().size(); ++f) {
            const double v = sqlite3_column_double(s, static_cast<int>(f) + 2);
            add(label, sat, summary_figures()[f], v);
            if (parameters.size() > 1)
              for (const auto& [path, value] : pars) {
                const std::string m = path + " = " + value + " (all cases)";
                if (!marginal.count(m)) marginal_order.push_back(m);
                marginal[m][sat][summary_figures()[f]].push_back(v);
              }
          }
        });
  auto emit = [&](const std::vector<std::string>& order, auto& table) {
    for (const auto& g : order)
      for (const auto& [sat, figs] : table[g])
        for (const auto& f : summary_figures()) {
          auto it = figs.find(f);
          if (it == figs.end()) continue;
          FigureStatistics st = statistics(it->second);
          st.group = g;
          st.satellite = sat;
          st.figure = f;
          out.rows.push_back(st);
        }
  };
  emit(group_order, values);
  // A key's marginal groups only when it takes more than one value.
  std::map<std::string, std::set<std::string>> distinct;
  for (const auto& [p, pars] : parameters)
    for (const auto& [path, value] : pars) distinct[path].insert(value);
  std::vector<std::string> varying;
  for (const auto& m : marginal_order)
    for (const auto& [path, values_of_path] : distinct)
      if (values_of_path.size() > 1 && m.compare(0, path.size() + 3, path + " = ") == 0) varying.push_back(m);
  emit(varying, marginal);
  return out;
}

std::string statistics_csv(const CampaignStatistics& s) {
  std::string out = "group,satellite,figure,count,mean,std,min,median,p90,max\n";
  for (const auto& r : s.rows)
    out += csv_field(r.group) + "," + csv_field(r.satellite) + "," + r.figure + "," + std::to_string(r.count) + "," +
           number(r.mean) + "," + number(r.std_dev) + "," + number(r.min) + "," + number(r.median) + "," +
           number(r.p90) + "," + number(r.max) + "\n";
  return out;
}

std::string statistics_table(const CampaignStatistics& s) {
  std::string out = "campaign " + s.name + ": " + std::to_string(s.finished) + " of " + std::to_string(s.cases) +
                    " cases finished";
  if (s.failed) out += ", " + std::to_string(s.failed) + " failed";
  out += "\n";
  std::string group, sat;
  char buf[256];
  for (const auto& r : s.rows) {
    if (r.group != group || r.satellite != sat) {
      group = r.group;
      sat = r.satellite;
      out += "\n" + group + " — " + sat + " (" + std::to_string(r.count) + " runs)\n";
      std::snprintf(buf, sizeof buf, "  %-30s %12s %12s %12s %12s %12s %12s\n", "figure", "mean", "std", "min",
                    "median", "p90", "max");
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "  %-30s %12.6g %12.4g %12.6g %12.6g %12.6g %12.6g\n", r.figure.c_str(), r.mean,
                  r.std_dev, r.min, r.median, r.p90, r.max);
    out += buf;
  }
  return out;
}

}  // namespace sk::campaign
