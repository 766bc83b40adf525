// The terminal progress bar of `stationkeep run`, `conjunction screen` and the single-case
// `campaign run` (sk/io/results.hpp): the bar and percentage drawn in place, an ETA once the rate is
// known, the elapsed time at the end (issue #18).
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "sk/io/results.hpp"

TEST(ProgressBar, BarPercentEtaAndEnd) {
  std::ostringstream out;
  const auto bar = sk::io::terminal_progress_bar(out);
  bar(0.0);
  EXPECT_EQ(out.str(), "\r[----------------------------------------]   0 %\033[K");  // no rate yet: no ETA
  out.str("");
  bar(0.25);
  EXPECT_TRUE(std::regex_match(out.str(), std::regex("\r\\[#{10}-{30}\\]  25 %  ETA [0-9]+m[0-9]{2}s\033\\[K")))
      << out.str();
  out.str("");
  bar(0.251);  // same percentage: not redrawn
  EXPECT_EQ(out.str(), "");
  bar(1.0);
  EXPECT_TRUE(std::regex_match(out.str(), std::regex("\r\\[#{40}\\] 100 %  [0-9]+m[0-9]{2}s\033\\[K\n"))) << out.str();
}
