// SPDX-License-Identifier: BSD-3-Clause
// End-to-end checks of `mcdpr compare`: the table, the data of Fig. 5, every plan's folder and the
// comparison's page.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_text.h"
#include "mcdpr/model/configuration.h"

namespace {

TEST(CliCompare, WritesTheTableTheFigureDataAndEveryPlan) {
  const std::string out = ::testing::TempDir() + "/compare";
  const Result r = RunCli("compare " + kExamples + "/mopick_scenario2.yaml -o " + out + " -q");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("bases' path, total (m)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("largest wheel accel. (rad/s^2)"), std::string::npos) << r.out;
  const std::string table = Slurp(out + "/compare.csv");
  EXPECT_EQ(table.rfind("planner,status,objective,sum_mu_N,min_mu_N,mean_mu_N,platform_path_m,"
                        "base_path_total_m,M1_path_m",
                        0),
            0u)
      << table;
  EXPECT_NE(table.find("\ndrive,optimal,"), std::string::npos) << table;
  // With no repairs (compare's default) the paper's and the greedy planner's motions break limits
  // between their nodes.
  EXPECT_NE(table.find("\npaper,infeasible,"), std::string::npos) << table;
  EXPECT_NE(table.find("\ngreedy,infeasible,"), std::string::npos) << table;
  EXPECT_EQ(Lines(table), 4);
  // The drive formulation's wheels keep their 25 rad/s^2 between the samples (within the
  // commands' feedback); the paper's points ask for far more of a differential drive.
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream cells(line);
    rows.emplace_back();
    for (std::string cell; std::getline(cells, cell, ',');) rows.back().push_back(cell);
  }
  const auto column = std::find(rows[0].begin(), rows[0].end(), "max_wheel_acceleration_rad_s2");
  ASSERT_NE(column, rows[0].end()) << table;
  const std::size_t c = column - rows[0].begin();
  EXPECT_LT(std::stod(rows[1][c]), 25.0 * 1.05) << table;
  EXPECT_GT(std::stod(rows[2][c]), 25.0 * 4) << table;
  const std::string figure = Slurp(out + "/path_length.csv");
  EXPECT_EQ(figure.rfind("step,t_s,drive_bases_m,drive_platform_m", 0), 0u);
  EXPECT_EQ(Lines(figure), 1 + 81);
  EXPECT_NE(Slurp(out + "/drive/plan.json").find("\"base_model\": \"differential_drive\""),
            std::string::npos);
  EXPECT_NE(Slurp(out + "/paper/plan.json").find("\"base_model\": \"points\""), std::string::npos);
  EXPECT_NE(Slurp(out + "/greedy/plan.json").find("\"planner\": \"greedy\""), std::string::npos);
}

#ifdef MCDPR_WITH_PLOTS
TEST(CliFigures, CompareDrawsTheComparisonAndLinksEachPlansPage) {
  const std::string out = ::testing::TempDir() + "/figures_compare";
  const Result r = RunCli("compare " + kExamples + "/mopick_scenario2.yaml -o " + out + " -q");
  EXPECT_EQ(r.code, 0) << r.out;
  ExpectFigures(out, {"comparison"});
  ExpectFigures(out + "/greedy", {"paths", "velocities", "margin"});
  ExpectFigures(out + "/drive", {"paths", "velocities", "margin"});
  ExpectFigures(out + "/paper", {"paths", "velocities", "margin"});
  const std::string page = Slurp(out + "/report.html");
  EXPECT_NE(page.find("href=\"drive/report.html\""), std::string::npos);
  EXPECT_NE(page.find("href=\"paper/report.html\""), std::string::npos);
  EXPECT_NE(page.find("href=\"greedy/report.html\""), std::string::npos);
  EXPECT_NE(page.find("<th>bases' path, total (m)</th>"), std::string::npos);
  EXPECT_EQ(Count(page, "src=\"data:image/png;base64,"), 1u);
}

#endif
}  // namespace
