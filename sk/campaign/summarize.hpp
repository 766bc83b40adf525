// Statistics of a campaign database (issue #19), in the manner of de Bruijn 2017 Tables 4.10 and
// 5.7 (mean and maximum over the Monte Carlo runs of each case): for every parameter case and
// satellite, and for every value of each swept or listed key over all other cases, the count,
// mean, standard deviation (n − 1), minimum, median, 90th percentile and maximum of each figure of
// the satellite_summary table. Percentiles interpolate linearly between order statistics
// (Hyndman and Fan 1996, definition 7, as numpy.percentile's default).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sk::campaign {

struct FigureStatistics {
  std::string group;      // "case 3: slot.longitude_deg = 19.2" or "slot.longitude_deg = 19.2 (all cases)"
  std::string satellite;
  std::string figure;     // a satellite_summary column, e.g. "dv_total_mps"
  std::size_t count = 0;
  double mean = 0, std_dev = 0, min = 0, median = 0, p90 = 0, max = 0;
  std::vector<double> values;  // the runs' values, ascending (the report's distributions)
};

struct CampaignStatistics {
  std::string name;
  std::uint64_t cases = 0, finished = 0, failed = 0;
  std::vector<FigureStatistics> rows;
  std::vector<std::pair<std::uint64_t, std::string>> failures;  // failed case index and its error
};

// The figures summarised (satellite_summary columns).
const std::vector<std::string>& summary_figures();

// Percentile q ∈ [0, 100] of `values` (sorted in place), definition 7 of Hyndman and Fan 1996.
double percentile(std::vector<double>& values, double q);

// Reads the database (read-only); InputError for a file that is not a campaign database.
CampaignStatistics summarize(const std::string& database);
std::string statistics_csv(const CampaignStatistics& s);
std::string statistics_table(const CampaignStatistics& s);  // for the terminal

}  // namespace sk::campaign
