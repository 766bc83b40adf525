// The report of a campaign (issue #19 with the reports of issue #18): DIR/report.html for the
// output directory of `stationkeep campaign`, self-contained like the run reports (plotly.js of
// Debian python3-plotly inlined; sk/io/report.hpp). It shows what de Bruijn 2017 Tables 4.10 and
// 5.7 tabulate — mean, maximum and spread of the Monte Carlo runs per case — as distributions: one
// box plot per figure (ΔV total / north–south / east–west, firings, propellant, maximum longitude
// and latitude deviation, time outside the box) with a box per parameter case and satellite and
// every run drawn as a point, the statistics table of `campaign summarize`, and the failed cases
// with their errors. The plotted numbers are the database's (read back by tests/python/test_report.py).
#pragma once

#include <string>

namespace sk::campaign {

// The report.html text of the campaign database `database`, with `plotly_js` inlined. Throws
// InputError for a file that is not a campaign database.
std::string campaign_report_html(const std::string& database, const std::string& plotly_js);

// Writes <directory>/report.html (atomically) for <directory>/campaign.sqlite; returns its path.
std::string write_campaign_report(const std::string& directory, const std::string& plotly_js);

}  // namespace sk::campaign
