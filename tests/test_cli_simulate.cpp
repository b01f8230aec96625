// SPDX-License-Identifier: BSD-3-Clause
// End-to-end checks of `mcdpr simulate`: the run beside the plan, the closed loop, bad replanning
// flags, the tracking figure.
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

#ifdef MCDPR_WITH_SIMULATION
TEST(CliSimulate, WritesTheRunAndItsVerdictBesideThePlan) {
  const std::string plan = ::testing::TempDir() + "/sim_plan";
  ASSERT_EQ(RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " + plan + " -q").code, 0);
  const std::string out = ::testing::TempDir() + "/sim_out";
  const Result r = RunCli("simulate " + plan + " -o " + out);
  EXPECT_NE(r.out.find("mopick_scenario2: platform error max"), std::string::npos) << r.out;
  const std::string summary = Slurp(out + "/sim.json");
  const bool passed = summary.find("\"passed\": true") != std::string::npos;
  EXPECT_EQ(r.code, passed ? 0 : 3) << r.out;
  EXPECT_NE(summary.find("\"real_time_factor\""), std::string::npos);
  // The start's statics, per base, and on the page the bases that cannot hold still.
  const nlohmann::json j = nlohmann::json::parse(summary);
  ASSERT_EQ(j["start_traction"]["bases"].size(), 4u);
  EXPECT_EQ(j["start_traction"]["bases"][0]["wheel_friction"], 0.8);
  const std::string page = Slurp(out + "/report.html");
  // Every base of the bundled start is held by its wheels: the page names none.
  EXPECT_EQ(Count(page, "to hold still with free-rolling casters"), 0u);
  const std::string csv = Slurp(out + "/sim.csv");
  EXPECT_EQ(
      csv.rfind("t_s,px_m,py_m,pz_m,px_plan_m,py_plan_m,pz_plan_m,error_m,cable1_tension_N", 0),
      0u);
  EXPECT_EQ(Lines(csv), 1 + 4001);  // 40 s at 100 Hz, both ends
  EXPECT_NE(Slurp(out + "/model.xml").find("<mujoco model=\"mcdpr_mopick_scenario2\">"),
            std::string::npos);
}

// The closed loop of the bundled crossing example: it validates, and every replan is a row of
// replans.csv, summed up in sim.json and on the page; Ctrl-C stops it.
TEST(CliSimulate, ReplanningWritesEveryReplanValidatesTheCrossingAndStopsOnCtrlC) {
  const std::string plan = ::testing::TempDir() + "/replan_plan";
  ASSERT_EQ(
      RunCli("plan " + kExamples + "/mopick_scenario1.yaml -o " + plan + " -q --no-plots").code, 0);
  const std::string out = ::testing::TempDir() + "/replan_out";
  const Result r = RunCli("simulate " + plan + " --replan --deadline 0 --actual-obstacles " +
                          kExamples + "/crossing_actual.yaml --no-plots -o " + out);
  EXPECT_EQ(r.code, 0) << r.out;
  const std::string csv = Slurp(out + "/replans.csv");
  EXPECT_EQ(csv.rfind("t_s,outcome,solver_status,iterations,solve_time_s,horizon_nodes", 0), 0u);
  const nlohmann::json j = nlohmann::json::parse(Slurp(out + "/sim.json"));
  EXPECT_EQ(j["replans"]["count"].get<int>() + 1, static_cast<int>(Lines(csv)));
  EXPECT_GT(j["replans"]["replanned"].get<int>(), j["replans"]["count"].get<int>() / 2);
  EXPECT_EQ(j["replans"]["period_s"], 0.5);
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_NE(Slurp(out + "/report.html").find("replans (replanned / kept / stopping)"),
            std::string::npos);
  // Ctrl-C 1.5 s in (the closed loop, between or inside replans; the run takes about 4 s): exit
  // 130, nothing written.
  const std::string stopped = ::testing::TempDir() + "/replan_interrupted";
  std::filesystem::remove_all(stopped);
  int code = 0;
  const double waited =
      SecondsToStop({"simulate", plan, "--replan", "--deadline", "0", "--actual-obstacles",
                     kExamples + "/crossing_actual.yaml", "--no-plots", "-o", stopped},
                    1.5, SIGINT, &code);
  EXPECT_LT(waited, 1.0);
  EXPECT_EQ(code, 130);
  EXPECT_FALSE(std::filesystem::exists(stopped));
}

// Replanning needs a differential-drive plan: a greedy plan's folder is refused, naming the flag.
TEST(CliSimulate, ReplanningAPlanWithoutWheelRatesExitsTwoAndWritesNothing) {
  const std::string plan = ::testing::TempDir() + "/replan_greedy";
  ASSERT_EQ(PlanGreedyScenarioTwo(plan).code, kGreedyExit);
  const std::string out = ::testing::TempDir() + "/replan_greedy_out";
  const Result r = RunCli("simulate " + plan + " --replan -o " + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--replan: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no differential-drive plan"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out + "/sim.json"));
  EXPECT_FALSE(std::filesystem::exists(out + "/replans.csv"));
}

// The closed loop's flags out of range or not numbers: exit 2 naming the flag, before anything
// is read or written.
TEST(CliSimulate, BadReplanningFlagsExitTwoNamingTheFlag) {
  const std::string out = ::testing::TempDir() + "/replan_bad_flags";
  std::filesystem::remove_all(out);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--period 0.01", "--period: must be in "},
      {"--period nan", "--period: must be a finite number"},
      {"--horizon inf", "--horizon: must be a finite number"},
      {"--deadline -1", "--deadline: must be "},
      {"--round-iterations 0", "--round-iterations: must be in "},
      {"--round-iterations 2.5", "--round-iterations: must be a whole number, got '2.5'"}};
  for (const auto& [flags, expected] : cases) {
    const Result r = RunCli("simulate /nonexistent_plan --replan " + flags + " -o " + out);
    EXPECT_EQ(r.code, 2) << flags << ": " << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << flags << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << flags;
  }
}

TEST(CliSimulate, AMissingPlanFolderExitsTwoAndWritesNothing) {
  const std::string out = ::testing::TempDir() + "/sim_missing_out";
  const Result r = RunCli("simulate /nonexistent_plan -o " + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/nonexistent_plan/scenario.yaml"), std::string::npos) << r.out;
  EXPECT_EQ(Slurp(out + "/sim.json"), "");
}

#endif

#ifdef MCDPR_WITH_PLOTS
#ifdef MCDPR_WITH_SIMULATION
// The simulation's paths and velocities are the plan's, waypoints included: the same files.
TEST(CliFigures, SimulateDrawsTheTrackingFigureAndThePlansOwn) {
  const std::string plan = ::testing::TempDir() + "/figures_sim_plan";
  ASSERT_EQ(PlanGreedyScenarioTwo(plan, "").code, kGreedyExit);
  const std::string out = ::testing::TempDir() + "/figures_sim";
  const Result r = RunCli("simulate " + plan + " -o " + out + " -q");
  EXPECT_TRUE(r.code == 0 || r.code == 3) << r.out;
  ExpectFigures(out, {"tracking", "paths", "velocities", "margin"});
  const std::string page = Slurp(out + "/report.html");
  EXPECT_NE(page.find("simulated in MuJoCo"), std::string::npos);
  EXPECT_NE(page.find("<th>platform error, max (m)</th>"), std::string::npos);
  EXPECT_EQ(Count(page, "src=\"data:image/png;base64,"), 4u);
  for (const char* figure : {"/paths.png", "/paths.svg", "/velocities.png", "/velocities.svg"}) {
    EXPECT_EQ(Slurp(out + figure), Slurp(plan + figure)) << figure;
  }
}

#endif
#endif
}  // namespace
