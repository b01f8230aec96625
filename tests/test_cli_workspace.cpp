// SPDX-License-Identifier: BSD-3-Clause
// End-to-end checks of `mcdpr workspace`: the map against `mcdpr evaluate`, bases from a plan step,
// bad options.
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

// Every 37th point of the map, evaluated by `mcdpr evaluate` with the start's bases: same mu.
TEST(CliWorkspace, TheGridAgreesWithEvaluateAtSampledPoints) {
  const std::string scenario = kExamples + "/mopick_scenario1.yaml";
  const std::string out = ::testing::TempDir() + "/workspace_s1";
  const Result r = RunCli("workspace " + scenario + " -o " + out + " --z 0.9 --resolution 0.05");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("workspace at z = 0.900 m, 141 x 101 points"), std::string::npos) << r.out;
  const std::vector<std::vector<double>> grid = ReadCsvNumbers(Slurp(out + "/workspace.csv"));
  ASSERT_EQ(grid.size(), 141u * 101u);
  // The start's bases (examples/mopick_scenario1.yaml), the layout of `evaluate --configs`.
  const std::string bases = ",0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8";
  std::string configs = "px,py,pz,b1x,b1y,b2x,b2y,b3x,b3y,b4x,b4y\n";
  std::vector<double> expected;
  for (std::size_t k = 0; k < grid.size(); k += 37) {
    char row[128];
    std::snprintf(row, sizeof row, "%.10g,%.10g,%.10g", grid[k][0], grid[k][1], grid[k][2]);
    configs += row + bases + "\n";
    expected.push_back(grid[k][3]);
  }
  const std::string csv = ::testing::TempDir() + "/workspace_configs.csv";
  WriteText(csv, configs);
  const Result e = RunCli("evaluate " + scenario + " --configs " + csv + " --format csv");
  ASSERT_EQ(e.code, 0) << e.out;
  const std::vector<std::vector<double>> evaluated = ReadCsvNumbers(e.out);
  ASSERT_EQ(evaluated.size(), expected.size());
  int feasible = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const double mu =
        evaluated[k][mcdpr::Config::Size(4)];  // after px..pz and 4 bases (x, y, heading)
    EXPECT_NEAR(mu, expected[k], 1e-8 * std::max(1.0, std::abs(mu))) << "sample " << k;
    feasible += mu >= 0;
  }
  EXPECT_GT(feasible, 0);  // the samples meet the feasible region too
#ifdef MCDPR_WITH_PLOTS
  ExpectFigures(out, {"workspace"});
  EXPECT_EQ(Count(Slurp(out + "/report.html"), "src=\"data:image/png;base64,"), 1u);
#endif
}

TEST(CliWorkspace, BasesFromAPlanStep) {
  const std::string plan = ::testing::TempDir() + "/workspace_plan";
  ASSERT_EQ(PlanGreedyScenarioTwo(plan, " --no-plots").code, kGreedyExit);
  const std::string scenario = kExamples + "/mopick_scenario2.yaml";
  const auto map = [&](const std::string& bases, const std::string& name) {
    const std::string out = ::testing::TempDir() + "/" + name;
    const Result r =
        RunCli("workspace " + scenario + " -o " + out + " --no-plots --resolution 0.1 " + bases);
    EXPECT_EQ(r.code, 0) << r.out;
    return Slurp(out + "/workspace.csv");
  };
  const std::string start = map("", "workspace_start");
  ASSERT_FALSE(start.empty());
  // Node 1 of a plan is the start; a later node has moved the bases.
  EXPECT_EQ(map("--bases " + plan + ":1", "workspace_node1"), start);
  EXPECT_EQ(map("--bases " + plan + "/plan.json:1", "workspace_file1"), start);
  const std::string later = map("--bases " + plan + ":60", "workspace_node60");
  EXPECT_FALSE(later.empty());
  EXPECT_NE(later, start);
}

TEST(CliWorkspace, BadOptionsExitTwoAndWriteNothing) {
  const std::string scenario = kExamples + "/mopick_scenario2.yaml";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--bases middle", "--bases: expected 'start' or PLAN:STEP, got 'middle'"},
      {"--bases /nonexistent/plan.json:3", "/nonexistent/plan.json"},
      {"--bases " + kExamples + ":x3", "--bases: 'x3' is not a step number"},
      {"--resolution 0.00001", "--resolution"},
      {"--resolution -1", "--resolution"},
  };
  for (const auto& [options, message] : cases) {
    const std::string out = ::testing::TempDir() + "/workspace_bad";
    std::filesystem::remove_all(out);
    const Result r = RunCli("workspace " + scenario + " -o " + out + " " + options);
    EXPECT_EQ(r.code, 2) << options << ": " << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << options << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << options;
  }
}

}  // namespace
