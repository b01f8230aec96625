// SPDX-License-Identifier: BSD-3-Clause
// End-to-end checks of `mcdpr evaluate`: the wrench feasibility of the start and of CSV
// configurations, and its bad input.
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

TEST(CliEvaluate, StartOfScenarioOneIsFeasible) {
  const Result r = RunCli("evaluate " + kExamples + "/mopick_scenario1.yaml");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\"wrench_feasible\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"capacity_margin\""), std::string::npos);
}

// Every cable's length, tipping-limited interval and tipping moment, and its base's traction
// (traction.h: 0.135 at the bundled start's heading, parallel to F0; less at the best heading,
// test_traction).
TEST(CliEvaluate, ReportsEveryCableAndItsBasesTraction) {
  const Result r = RunCli("evaluate " + kExamples + "/mopick_scenario1.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  const nlohmann::json& cables = j[0]["cables"];
  ASSERT_EQ(cables.size(), 4u);
  for (const nlohmann::json& c : cables) {
    EXPECT_NEAR(c["length"].get<double>(), 1.2, 1e-12);  // sqrt(0.8^2 + 0.8^2 + 0.4^2)
    EXPECT_EQ(c["interval"], nlohmann::json({0.0, 15.0}));
    EXPECT_LT(c["worst_tipping_moment"].get<double>(), 0);
    const double at_heading = c["traction"]["at_heading"]["wheel_friction"];
    const double best = c["traction"]["best_heading"]["wheel_friction"];
    EXPECT_EQ(c["traction"]["at_heading"]["heading"], 0.0);
    EXPECT_NEAR(at_heading, 0.134687, 1e-6) << c.dump();
    EXPECT_GT(best, 0.0);
    EXPECT_LT(best, at_heading);
  }
}

TEST(CliEvaluate, CsvConfigurations) {
  const std::string csv = ::testing::TempDir() + "/configs.csv";
  FILE* f = fopen(csv.c_str(), "w");
  ASSERT_NE(f, nullptr);
  fputs("px,py,pz,b1x,b1y,b2x,b2y,b3x,b3y,b4x,b4y\n", f);
  fputs("1.2,2.0,1.0,0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8\n", f);
  fputs("5.0,2.0,1.0,0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8\n", f);
  fclose(f);
  const Result r =
      RunCli("evaluate " + kExamples + "/mopick_scenario1.yaml --configs " + csv + " --format csv");
  EXPECT_EQ(r.code, 0) << r.out;
  // Header plus two rows; the second pose (platform outside the bases) is infeasible.
  int lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 3) << r.out;
  EXPECT_NE(r.out.find("mu_N,wrench_feasible"), std::string::npos);
}

TEST(CliEvaluate, BadInputExitsTwoWithPosition) {
  const Result r = RunCli("evaluate /nonexistent.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("/nonexistent.yaml: cannot read"), std::string::npos) << r.out;
}

// A header is a first line with no number; any other bad field is an error with its line and
// column, never a row silently taken for a header; a directory is not a file.
TEST(CliEvaluate, ConfigurationRowsAreNumbersOrAnError) {
  const std::string scenario = kExamples + "/mopick_scenario1.yaml";
  const std::string good = "1.2,2.0,1.0,0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"1.2abc,2.0,1.0,0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8\n" + good,
       ":1: column 1: '1.2abc' is not a number"},
      {"\"1.2\",2.0,1.0,0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8\n",
       ":1: column 1: '\"1.2\"' is not a number"},
      {good + "px,py,pz,b1x,b1y,b2x,b2y,b3x,b3y,b4x,b4y\n", ":2: column 1: 'px' is not a number"},
      {good + "1.2,2.0,nan,0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8\n",
       ":2: column 3: 'nan' is not a finite number"},
      {good + "1.2,2.0,1.0,0.4,1.2,2.0,1.2,2.0,2.8,0.4,\n", ":2: column 11: '' is not a number"}};
  for (const auto& [text, expected] : cases) {
    const std::string csv = ::testing::TempDir() + "/bad_configs.csv";
    WriteText(csv, text);
    const Result r = RunCli("evaluate " + scenario + " --configs " + csv);
    EXPECT_EQ(r.code, 2) << text << r.out;
    EXPECT_NE(r.out.find(csv + expected), std::string::npos) << text << r.out;
  }
  const Result dir = RunCli("evaluate " + scenario + " --configs " + ::testing::TempDir());
  EXPECT_EQ(dir.code, 2) << dir.out;
  EXPECT_NE(dir.out.find("is a directory, not a configurations file"), std::string::npos)
      << dir.out;
}

}  // namespace
