// The run's report: the summary's JSON, the CSV log, the gnuplot PNGs, with
// names and titles a user might give (quotes, spaces).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "host/sim/report.hpp"

namespace {

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

bool exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && st.st_size > 0;
}

TEST(Report, SummaryIsFlatJsonInOrderWithStringsEscaped) {
  host::Summary s;
  s.number("sim_time_s", 2.5);
  s.boolean("fell", false);
  s.text("robot", "fumanoid\"2009\\");
  std::string j = s.json();
  EXPECT_NE(j.find("\"sim_time_s\": 2.5"), std::string::npos) << j;
  EXPECT_NE(j.find("\"fell\": false"), std::string::npos) << j;
  EXPECT_NE(j.find("\"robot\": \"fumanoid\\\"2009\\\\\""), std::string::npos) << j;
  EXPECT_LT(j.find("sim_time_s"), j.find("fell"));
}

TEST(Report, CsvLogHasTheHeaderAndOneLinePerRow) {
  std::string path = ::testing::TempDir() + "report_test.csv";
  host::CsvLog log;
  std::string error;
  ASSERT_TRUE(log.open(path, {"time_s", "a"}, error)) << error;
  log.row({0.0, 1.5});
  log.row({0.01, -2.0});
  log.close();
  EXPECT_EQ(read_file(path), "time_s,a\n0,1.5\n0.01,-2\n");
  std::remove(path.c_str());
  EXPECT_FALSE(log.open("/no/such/dir/x.csv", {"t"}, error));
  EXPECT_FALSE(error.empty());
}

// `dir`/log.csv (the directory made): ten rows of time_s and x; "" when
// that fails.
std::string ten_rows(const std::string& dir) {
  std::string csv = dir + "/log.csv";
  std::string error;
  host::CsvLog log;
  if (!host::make_directories(dir, error) || !log.open(csv, {"time_s", "x"}, error)) return "";
  for (int i = 0; i < 10; ++i) log.row({i * 0.1, i * 1.0});
  log.close();
  return csv;
}

TEST(Report, PlotsWithQuotesInTitlesAndDirectoryAreDrawn) {
  std::string dir = ::testing::TempDir() + "report's plots";
  std::string csv = ten_rows(dir);
  std::string error;
  ASSERT_FALSE(csv.empty());
  std::vector<host::Plot> plots = {{"trunk", "io_fw's estimate", "deg", {{2, "x's value"}}},
                                   {"empty", "no series", "-", {}}};
  ASSERT_TRUE(host::plot_csv(csv, dir, plots, error)) << error;
  EXPECT_TRUE(exists(dir + "/trunk.png"));
  EXPECT_FALSE(exists(dir + "/empty.png"));
}

TEST(Report, APlotsTimeRangeAndASeriesScaleReachGnuplot) {
  // The walk's few-steps figures (walk_ankle: a range of the run, the
  // ankle offset's negative as eq. 7.28's torque).
  std::string dir = ::testing::TempDir() + "report_range";
  std::string csv = ten_rows(dir);
  std::string error;
  ASSERT_FALSE(csv.empty());
  host::Plot few{"few", "a few", "deg", {{2, "x"}, {2, "-x", -1}}};
  few.from_s = 0.2;
  few.to_s = 0.5;
  host::Plot all{"all", "all", "deg", {{2, "x"}}};
  ASSERT_TRUE(host::plot_csv(csv, dir, {few, all}, error)) << error;
  EXPECT_TRUE(exists(dir + "/few.png"));
  std::ifstream in(dir + "/plots.gp");
  std::string script((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("set xrange [0.2:0.5]"), std::string::npos) << script;
  EXPECT_NE(script.find("using 1:($2*-1)"), std::string::npos) << script;
  EXPECT_NE(script.find("set xrange [*:*]"), std::string::npos) << "the next plot the whole run again";
}

}  // namespace
