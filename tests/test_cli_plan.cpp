// SPDX-License-Identifier: BSD-3-Clause
// End-to-end checks of `mcdpr plan`: its files, exit codes, flags, Ctrl-C, the drive plans'
// commands and the corpus of bad scenarios.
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

TEST(CliPlan, WritesAPlanFileAndExitsZero) {
  const std::string out = ::testing::TempDir() + "/plan_ok";
  const Result r = RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " + out + " --quiet");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("mopick_scenario2: optimal"), std::string::npos) << r.out;
  const std::string plan = Slurp(out + "/plan.json");
  EXPECT_NE(plan.find("\"format\": \"mcdpr-plan/1\""), std::string::npos);
  EXPECT_NE(plan.find("\"status\": \"optimal\""), std::string::npos);
  EXPECT_NE(plan.find("\"step\": 81"), std::string::npos);
  EXPECT_EQ(plan.find("\"step\": 82"), std::string::npos);
  EXPECT_NE(plan.find("\"motion\""), std::string::npos);
  // The solver record names the linear solver; no solve of the bundled scenario hands over.
  const nlohmann::json solver = nlohmann::json::parse(plan)["solver"];
  EXPECT_EQ(solver["linear_solver"], "ldl");
  EXPECT_EQ(solver["hand_overs"], nlohmann::json::array());
  EXPECT_EQ(Slurp(out + "/trajectory.csv").rfind("t_s,px_m,py_m,pz_m,vx_m_s", 0), 0u);
  EXPECT_EQ(Slurp(out + "/wheels.csv").rfind("t_s,M1_left_rad_s,M1_right_rad_s", 0), 0u);
  EXPECT_EQ(Slurp(out + "/cables.csv").rfind("t_s,cable1_length_m,cable1_rate_m_s", 0), 0u);
}

TEST(CliPlan, SeveralStartsReportEachAndRecordThemInThePlan) {
  const std::string out = ::testing::TempDir() + "/plan_starts";
  const Result r = RunCli("plan " + kExamples +
                          "/mopick_scenario1.yaml --formulation paper --repairs 0 --no-plots "
                          "--starts 2 --threads 2 -o " +
                          out);
  EXPECT_EQ(r.code, 3) << r.out;  // without repairs the paper's motion breaks limits
  EXPECT_NE(r.out.find("start 1 (routed: key poses at the waypoints"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("start 2 (routed: key poses of formation rank 0, grid paths passing left)"),
            std::string::npos)
      << r.out;
  const nlohmann::json plan = nlohmann::json::parse(Slurp(out + "/plan.json"));
  ASSERT_EQ(plan["starts"].size(), 2u);
  const double best = std::min(plan["starts"][0]["objective"].get<double>(),
                               plan["starts"][1]["objective"].get<double>());
  EXPECT_EQ(plan["objective"].get<double>(), best);
  for (const char* bad : {"--starts 0", "--starts 65", "--threads 0", "--threads x"}) {
    const Result b =
        RunCli("plan " + kExamples + "/mopick_scenario1.yaml -o " + out + "_bad " + bad);
    EXPECT_EQ(b.code, 2) << bad << b.out;
    EXPECT_NE(b.out.find(std::string(bad).substr(0, std::string(bad).find(' '))), std::string::npos)
        << b.out;
  }
}

// One verdict for every planner: the paper formulation reproduces the paper's nodes, and its
// motion, whose bases turn as points do, is judged by the limits the scenario states.
TEST(CliPlan, ThePaperFormulationsMotionBreaksTheWheelAccelerationBoundAndExitsThree) {
  const std::string out = ::testing::TempDir() + "/plan_paper_verdict";
  const Result r = RunCli("plan " + kExamples +
                          "/mopick_scenario1.yaml --formulation paper --no-plots -q -o " + out);
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("infeasible"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("> max_wheel_acceleration 25 rad/s^2"), std::string::npos) << r.out;
  const nlohmann::json plan = nlohmann::json::parse(Slurp(out + "/plan.json"));
  EXPECT_EQ(plan["status"], "infeasible");
  EXPECT_EQ(plan["motion"]["feasible"], false);
  EXPECT_EQ(plan["violations"], nlohmann::json::array());  // its nodes hold every constraint
}

TEST(CliPlan, ProgressGoesToStderrUnlessQuiet) {
  const std::string out = ::testing::TempDir() + "/plan_progress";
  const Result r =
      RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " + out + " --max-iter 3");
  EXPECT_NE(r.out.find("iter    3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("violation"), std::string::npos) << r.out;
}

TEST(CliPlan, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = ::testing::TempDir() + "/plan_bad";
  const std::string bad = ::testing::TempDir() + "/bad_scenario.yaml";
  WriteText(bad, Replace(Slurp(kExamples + "/mopick_scenario1.yaml"), "length_max: 2.5",
                         "length_max: 0.1"));
  const Result r = RunCli("plan " + bad + " -o " + dir);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("robot.cables.length_max: must be > length_min"), std::string::npos)
      << r.out;
  EXPECT_EQ(Slurp(dir + "/plan.json"), "");
}

TEST(CliPlan, UnreachableWaypointExitsThreeWithTheReason) {
  const std::string dir = ::testing::TempDir() + "/plan_unreachable";
  const std::string file = ::testing::TempDir() + "/unreachable.yaml";
  std::string text = Slurp(kExamples + "/mopick_scenario1.yaml");
  text = Replace(text, "length_max: 2.5", "length_max: 0.6");
  text = Replace(text, "position: [5.4, 3.4, 0.85]", "position: [5.4, 3.4, 0.5]");
  WriteText(file, text);
  const Result r = RunCli("plan " + file + " -o " + dir + " -q");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("infeasible"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("waypoint P2 (step 32): cable 1 length >= 0.7 m > length_max 0.6 m"),
            std::string::npos)
      << r.out;
  // The plan file records the verdict and the reason.
  EXPECT_NE(Slurp(dir + "/plan.json").find("\"status\": \"infeasible\""), std::string::npos);
}

// NaN and infinity in numeric flags, a sample count above the limit, a tiny dt and output
// folders that cannot be written: each refused at once with its flag, exit 2, nothing written.
TEST(CliPlan, BadFlagValuesAndOutputFoldersExitTwoBeforePlanning) {
  const std::string s1 = kExamples + "/mopick_scenario1.yaml";
  const std::string out = ::testing::TempDir() + "/plan_bad_flags";
  std::filesystem::remove_all(out);
  const std::string blocker = ::testing::TempDir() + "/plan_bad_flags_file";
  WriteText(blocker, "a file");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"plan " + s1 + " -o " + out + " --dt nan", "--dt: must be a finite number, got 'nan'"},
      {"plan " + s1 + " -o " + out + " --k1 nan", "--k1: must be a finite number"},
      {"plan " + s1 + " -o " + out + " --rate inf", "--rate: must be a finite number"},
      {"plan " + s1 + " -o " + out + " --dt 1e-9", "--dt: must be in 0.001 .. 100000, got 1e-9"},
      {"plan " + s1 + " -o " + out + " --steps 2.5", "--steps: must be a whole number, got '2.5'"},
      {"plan " + s1 + " -o " + out + " --threads two", "--threads: must be a whole number"},
      {"plan " + s1 + " -o " + out + " --rate 10000", "above the limit of 50000"},
      {"workspace " + s1 + " -o " + out + " --z inf", "--z: must be a finite number"},
      {"plan " + s1 + " -o " + blocker, "is a file, not a folder"},
      {"plan " + s1 + " -o " + blocker + "/sub", "is a file: no folder can be made under it"},
      {"plan " + s1 + " -o /proc/mcdpr", "-o /proc/mcdpr: cannot write in /proc"},
      {"plan " + s1 + " -o ''", "-o: the output folder is empty"},
      {"plan " + s1 + " -o " + out + " --init " + ::testing::TempDir(),
       "is a directory, not a plan file"}};
  for (const auto& [args, expected] : cases) {
    const auto begin = std::chrono::steady_clock::now();
    const Result r = RunCli(args);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << args << ": " << r.out;
    EXPECT_LT(seconds, 10) << args;  // refused before any planning
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

// Bad input (2), an infeasible task (3, above) and a bug (4) are told apart by code and message.
TEST(CliPlan, AnInternalErrorHasItsOwnCodeAndSaysSo) {
  const std::string out = ::testing::TempDir() + "/plan_internal";
  std::filesystem::remove_all(out);
  const Result r = RunCli("evaluate " + kExamples + "/mopick_scenario2.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  const Result bug = RunCli(
      "plan " + kExamples + "/mopick_scenario2.yaml -o " + out + " -q --planner greedy --no-plots",
      "MCDPR_INJECT_FAULT=internal");
  EXPECT_EQ(bug.code, 4) << bug.out;
  EXPECT_EQ(bug.out.rfind("internal error: injected fault", 0), 0u) << bug.out;
  EXPECT_NE(bug.out.find("a bug in mcdpr"), std::string::npos) << bug.out;
  EXPECT_EQ(Slurp(out + "/plan.json"), "");
  // A malformed flag value is bad input, not a bug.
  const Result usage = RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " + out +
                              " --ipopt-option no_equals_sign");
  EXPECT_EQ(usage.code, 2) << usage.out;
  EXPECT_EQ(usage.out.rfind("error: --ipopt-option: expected NAME=VALUE", 0), 0u) << usage.out;
  // An output folder that cannot be written is named, and is bad input.
  const std::string blocker = ::testing::TempDir() + "/plan_blocker";
  WriteText(blocker, "a file, not a folder");
  const Result unwritable = RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " + blocker +
                                   "/sub -q --planner greedy --no-plots");
  EXPECT_EQ(unwritable.code, 2) << unwritable.out;
  EXPECT_NE(unwritable.out.find("plan_blocker"), std::string::npos) << unwritable.out;
  EXPECT_EQ(unwritable.out.find("internal error"), std::string::npos) << unwritable.out;
}

TEST(CliPlan, RejectsAnUnknownIpoptOption) {
  const Result r = RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " +
                          ::testing::TempDir() + "/plan_opt --ipopt-option no_such_option=1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("IPOPT rejected the option no_such_option=1"), std::string::npos) << r.out;
  // One IPOPT refuses only when it solves: a usage error too, before any planning.
  const Result hsl = RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " +
                            ::testing::TempDir() + "/plan_opt --ipopt-option linear_solver=ma27");
  EXPECT_EQ(hsl.code, 2) << hsl.out;
  EXPECT_NE(hsl.out.find("error: --ipopt-option: IPOPT refused the options when solving"),
            std::string::npos)
      << hsl.out;
  EXPECT_NE(hsl.out.find("MA27 not available"), std::string::npos) << hsl.out;
  EXPECT_EQ(hsl.out.find("violated"), std::string::npos) << hsl.out;
}

TEST(CliPlan, GreedyPlannerWritesTheSamePlanFiles) {
  const std::string out = ::testing::TempDir() + "/plan_greedy";
  const Result r = PlanGreedyScenarioTwo(out);
  EXPECT_EQ(r.code, kGreedyExit) << r.out;
  EXPECT_NE(r.out.find("mopick_scenario2: infeasible"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("between nodes: "), std::string::npos) << r.out;
  const std::string plan = Slurp(out + "/plan.json");
  EXPECT_NE(plan.find("\"format\": \"mcdpr-plan/1\""), std::string::npos);
  EXPECT_NE(plan.find("\"planner\": \"greedy\""), std::string::npos);
  EXPECT_NE(plan.find("\"step\": 81"), std::string::npos);
  EXPECT_EQ(Slurp(out + "/wheels.csv").rfind("t_s,M1_left_rad_s,M1_right_rad_s", 0), 0u);
}

// --tipping-heading worst_case plans for every heading of the bases: the tipping limits, and so
// mu at the given start, are those of the worst heading (5.83 N against 8.77 N parallel to F0:
// `mcdpr evaluate` of the start with robot.tipping_heading worst_case gives the same).
TEST(CliPlan, TippingHeadingOverrideChecksEveryHeading) {
  const std::string scenario = kExamples + "/mopick_scenario2.yaml";
  const std::string fixed_dir = ::testing::TempDir() + "/heading_fixed";
  const std::string any_dir = ::testing::TempDir() + "/heading_any";
  const Result fixed = PlanGreedyScenarioTwo(fixed_dir, " --no-plots");
  const Result any = PlanGreedyScenarioTwo(any_dir, " --no-plots --tipping-heading worst_case");
  EXPECT_EQ(fixed.code, kGreedyExit) << fixed.out;
  EXPECT_EQ(any.code, kGreedyExit) << any.out;
  const auto start_margin = [](const std::string& dir) {
    return nlohmann::json::parse(Slurp(dir + "/plan.json"))["nodes"][0]["capacity_margin"]
        .get<double>();
  };
  EXPECT_NEAR(start_margin(fixed_dir), 8.77433, 1e-5);
  EXPECT_NEAR(start_margin(any_dir), 5.83102, 1e-5);
  const Result bad = RunCli("plan " + scenario + " -o " + ::testing::TempDir() +
                            "/heading_bad --tipping-heading sideways");
  EXPECT_EQ(bad.code, 2) << bad.out;
}

TEST(CliPlan, UnknownPlannerExitsTwo) {
  const std::string out = ::testing::TempDir() + "/plan_unknown";
  const Result r =
      RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " + out + " --planner astar");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--planner"), std::string::npos) << r.out;
  EXPECT_EQ(Slurp(out + "/plan.json"), "");
}

// The acceptance of the differential-drive plans, from the files a user gets: optimal with no
// repair and a clean dense check at 100 Hz; every wheel speed and acceleration (finite differences
// of wheels.csv) within its bound; the wheel speeds, held over each sample period, drive the
// bases along the written paths within 1 cm; mu recomputed at the written headings (mcdpr
// evaluate of the nodes) is the plan's; no cable passes through a table or an obstacle (a
// violation of the dense check).
class CliDrivePlan : public ::testing::TestWithParam<const char*> {};

TEST_P(CliDrivePlan, IsWhatTheWheelsCanDrive) {
  const std::string out = ::testing::TempDir() + "/drive_" + GetParam();
  const std::string scenario = kExamples + "/" + GetParam();
  const Result r = RunCli("plan " + scenario + " -o " + out + " --no-plots -q");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json plan = nlohmann::json::parse(Slurp(out + "/plan.json"));
  EXPECT_EQ(plan["status"], "optimal");
  EXPECT_EQ(plan["base_model"], "differential_drive");
  EXPECT_EQ(plan["motion"]["feasible"], true) << plan["motion"].dump();
  // Kobuki's wheels of the bundled scenarios.
  const double radius = 0.035, separation = 0.23, max_speed = 20, max_acceleration = 25;
  auto wheels = CsvColumns(Slurp(out + "/wheels.csv"));
  auto paths = CsvColumns(Slurp(out + "/trajectory.csv"));
  const std::vector<double>& t = wheels["t_s"];
  ASSERT_GT(t.size(), 1000u);
  for (const std::string base : {"M1", "M2", "M3", "M4"}) {
    const std::vector<double>&left = wheels[base + "_left_rad_s"],
          &right = wheels[base + "_right_rad_s"];
    double x = paths[base + "_x_m"][0], y = paths[base + "_y_m"][0];
    double heading = paths[base + "_heading_rad"][0], drift = 0, fastest = 0, hardest = 0;
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      const double dt = t[k + 1] - t[k];
      fastest = std::max({fastest, std::abs(left[k]), std::abs(right[k])});
      hardest = std::max(
          {hardest, std::abs(left[k + 1] - left[k]) / dt, std::abs(right[k + 1] - right[k]) / dt});
      // The arc the held wheel speeds drive.
      const double v = radius * (left[k] + right[k]) / 2;
      const double w = radius * (right[k] - left[k]) / separation;
      if (std::abs(w * dt) < 1e-9) {
        x += v * dt * std::cos(heading);
        y += v * dt * std::sin(heading);
      } else {
        x += v / w * (std::sin(heading + w * dt) - std::sin(heading));
        y -= v / w * (std::cos(heading + w * dt) - std::cos(heading));
      }
      heading += w * dt;
      drift = std::max(
          drift, std::hypot(x - paths[base + "_x_m"][k + 1], y - paths[base + "_y_m"][k + 1]));
    }
    EXPECT_LE(fastest, max_speed) << base;
    EXPECT_LE(hardest, max_acceleration) << base;
    EXPECT_LE(drift, 0.01) << base;
  }
  // mu at the nodes' headings, recomputed by mcdpr evaluate from the written nodes.
  std::string configs;
  for (const auto& n : plan["nodes"]) {
    char platform[96];
    std::snprintf(platform, sizeof platform, "%.17g,%.17g,%.17g", n["platform"][0].get<double>(),
                  n["platform"][1].get<double>(), n["platform"][2].get<double>());
    configs += platform;
    for (int j = 0; j < 4; ++j) {
      char cell[96];
      std::snprintf(cell, sizeof cell, ",%.17g,%.17g,%.17g", n["bases"][j][0].get<double>(),
                    n["bases"][j][1].get<double>(), n["headings"][j].get<double>());
      configs += cell;
    }
    configs += "\n";
  }
  const std::string file = out + "_nodes.csv";
  WriteText(file, configs);
  const Result e = RunCli("evaluate " + scenario + " --configs " + file + " --format csv");
  ASSERT_EQ(e.code, 0) << e.out;
  const std::vector<double> mu = CsvColumns(e.out)["mu_N"];
  ASSERT_EQ(mu.size(), plan["nodes"].size());
  for (std::size_t i = 1; i < mu.size(); ++i) {
    EXPECT_NEAR(mu[i], plan["nodes"][i]["capacity_margin"].get<double>(), 1e-4) << i;
    EXPECT_GE(mu[i], 0) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, CliDrivePlan,
                         ::testing::Values("mopick_scenario1.yaml", "mopick_scenario2.yaml"));

// Every bad scenario of tests/data/bad/expected.tsv is refused by plan and evaluate with exit 2,
// its expected message, and nothing written.
// Fifty bases on a ring around the start is a valid scenario, but its greedy walk would take
// minutes: it is refused before any work, naming the keys and the limit, with nothing written.
TEST(CliBadInput, AGreedyWalkAboveItsWorkLimitIsRefusedAtOnce) {
  std::string text = Slurp(kExamples + "/mopick_scenario1.yaml");
  const std::size_t from = text.find("    - {name: M1,");
  const std::size_t to = text.find("  min_base_distance: 0.7");
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  std::string ring;
  for (int j = 0; j < 50; ++j) {
    const double a = 2 * M_PI * j / 50;
    char entry[96];
    std::snprintf(entry, sizeof entry, "    - {name: R%d, start: [%.4f, %.4f]}\n", j + 1,
                  1.2 + 0.9 * std::cos(a), 2.0 + 0.9 * std::sin(a));
    ring += entry;
  }
  text.replace(from, to - from, ring);
  text.replace(text.find("  min_base_distance: 0.7"), 24, "  min_base_distance: 0.1");
  const std::string scenario = ::testing::TempDir() + "/fifty_bases.yaml";
  WriteText(scenario, text);
  const std::string out = ::testing::TempDir() + "/fifty_bases_plan";
  std::filesystem::remove_all(out);
  // compare is refused by the transcription's limit first, and names the greedy walk's.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"plan --planner greedy",
       ": task.steps, robot.bases: a greedy walk of N = 47 steps with 50 bases (N p^2 = 117500) "
       "is above its limit of 12032"},
      {"compare",
       ": robot.bases: 50 bases, the direct transcription plans at most 8 (the greedy "
       "planner walks more, up to N p^2 = 12032)"}};
  for (const auto& [command, message] : cases) {
    const Result r = RunCli(command + " " + scenario + " -o " + out + " -q");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(scenario + message), std::string::npos) << command << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << command;
  }
}

TEST(CliBadInput, EveryFileOfTheCorpusIsRefusedWithItsMessageAndNothingWritten) {
  const std::string dir = std::string(MCDPR_TEST_DATA_DIR) + "/bad";
  std::istringstream golden(Slurp(dir + "/expected.tsv"));
  // Too big to keep in the repository: made here.
  const std::string big = ::testing::TempDir() + "/ten_megabytes.yaml";
  WriteText(big, std::string(10 << 20, '#'));
  int files = 0;
  for (std::string line; std::getline(golden, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    const std::string name = line.substr(0, tab), expected = line.substr(tab + 1);
    const std::string file = name == "ten_megabytes.yaml" ? big : dir + "/" + name;
    const std::string out = ::testing::TempDir() + "/bad_" + name;
    const Result plan = RunCli("plan " + file + " -o " + out + " -q");
    EXPECT_EQ(plan.code, 2) << name << ": " << plan.out;
    EXPECT_NE(plan.out.find(expected), std::string::npos) << name << ": " << plan.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << name << ": " << out << " was created";
    const Result evaluate = RunCli("evaluate " + file);
    EXPECT_EQ(evaluate.code, 2) << name << ": " << evaluate.out;
    EXPECT_NE(evaluate.out.find(expected), std::string::npos) << name << ": " << evaluate.out;
    ++files;
  }
  EXPECT_GE(files, 40);
}

// Ctrl-C during a plan: it stops within a second, writes nothing and exits 130.
TEST(CliPlan, SigintStopsWithinASecondAndWritesNothing) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const std::string out = ::testing::TempDir() + "/plan_signal_" + std::to_string(signal);
    int code = 0;
    // 0.4 s: inside the planning.
    const double waited = SecondsToStop({"plan", kExamples + "/mopick_scenario1.yaml", "-o", out},
                                        0.4, signal, &code);
    EXPECT_LT(waited, 1.0) << "signal " << signal;
    EXPECT_EQ(code, 130) << "signal " << signal;
    EXPECT_FALSE(std::filesystem::exists(out)) << "signal " << signal;
  }
}

// SIGTERM 1 s into the other long phases: the initial guess of a task among 995 obstacles, the
// motion's sampling, commands and check (the greedy nodes are planned in 0.3 s; 49 600 samples
// take about 2.5 s) and evaluate's rows (14 ms each).
TEST(CliPlan, SigintStopsEveryLongPhaseWithinASecond) {
  const std::string csv = ::testing::TempDir() + "/many_configs.csv";
  std::string rows;
  for (int k = 0; k < 10000; ++k) rows += "1.2,2.0,1.0,0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8\n";
  WriteText(csv, rows);
  // 995 small obstacles beside the task on a 27 m floor: the routing grids and key poses.
  std::string crowded = Replace(Slurp(kExamples + "/mopick_scenario1.yaml"),
                                "floor: {x: [0.0, 7.0]", "floor: {x: [0.0, 27.0]");
  std::string obstacles = "  obstacles:\n";
  for (int k = 0; k < 995; ++k) {
    obstacles += "    - {name: o" + std::to_string(k) + ", center: [" +
                 std::to_string(10 + (k % 50) * 0.3) + ", " +
                 std::to_string(0.3 + (k / 50) * 0.22) + "], radius: 0.05, height: 1.0}\n";
  }
  crowded = Replace(crowded, "  obstacles:", obstacles.substr(0, obstacles.size() - 1));
  const std::string crowded_file = ::testing::TempDir() + "/crowded.yaml";
  WriteText(crowded_file, crowded);
  const std::string out = ::testing::TempDir() + "/plan_signal_motion";
  std::filesystem::remove_all(out);
  const std::vector<std::vector<std::string>> runs = {
      {"plan", crowded_file, "-o", out, "--formulation", "paper", "--no-plots"},
      {"plan", kExamples + "/mopick_scenario2.yaml", "-o", out, "--planner", "greedy", "--repairs",
       "0", "--no-plots", "--rate", "1240"},
      // 1 s into the motion's phases or into writing its files (which the run then takes back):
      // the whole run took 1.17-1.21 s on docs/benchmarks.md's machine in its fast spell.
      {"plan", kExamples + "/mopick_scenario2.yaml", "-o", out, "--planner", "greedy", "--repairs",
       "0", "--no-plots", "--rate", "1100"},
      {"evaluate", kExamples + "/mopick_scenario1.yaml", "--configs", csv},
      // 1.4 million points: the map (0.5 s), then the CSV text (about 3 s).
      {"workspace", kExamples + "/mopick_scenario1.yaml", "-o", out, "--resolution", "0.005",
       "--no-plots"}};
  for (const std::vector<std::string>& args : runs) {
    int code = 0;
    const double waited = SecondsToStop(args, 1.0, SIGTERM, &code);
    EXPECT_LT(waited, 1.0) << args[0];
    EXPECT_EQ(code, 130) << args[0];
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A plan written over an older plan folder leaves nothing of the older run behind it.
TEST(CliPlan, ReplacesAnEarlierRunsFilesInItsFolder) {
  const std::string out = ::testing::TempDir() + "/plan_over_earlier";
  std::filesystem::create_directories(out);
  for (const char* name : {"plan.json", "sim.json", "sim.csv", "model.xml"}) {
    WriteText(out + "/" + name, "from an earlier run");
  }
  WriteText(out + "/notes.txt", "the user's");
  const Result r = PlanGreedyScenarioTwo(out);
  EXPECT_EQ(r.code, kGreedyExit) << r.out;
  EXPECT_NE(Slurp(out + "/plan.json").find("mcdpr-plan/1"), std::string::npos);
  for (const char* name : {"sim.json", "sim.csv", "model.xml"}) {
    EXPECT_FALSE(std::filesystem::exists(out + "/" + name)) << name;
  }
  EXPECT_EQ(Slurp(out + "/notes.txt"), "the user's");
}

// FORMAT.md's general robots are read and validated; what cannot be computed for them yet is
// refused as bad input, naming the key that makes the robot general, with nothing written.
TEST(CliPlan, AGeneralRobotIsReadThenRefusedNamingWhatMakesItGeneral) {
  const std::string out = ::testing::TempDir() + "/general";
  for (const char* file : {"fastkit_like.yaml", "fixed_cdpr8.yaml"}) {
    for (const std::string& command : {"plan", "compare", "workspace"}) {
      const Result r = RunCli(command + " " + kExamples + "/" + file + " -o " + out);
      EXPECT_EQ(r.code, 2) << command << " " << file << ": " << r.out;
      EXPECT_NE(r.out.find("robot.platform.inertia: a general robot"), std::string::npos) << r.out;
      EXPECT_FALSE(std::filesystem::exists(out)) << command << " " << file;
    }
  }
  // evaluate: the fixed robot's box of tensions is evaluated at every pose of its task; the
  // FASTKIT-like robot's coupled tensions are named as what is not built.
  const Result fixed = RunCli("evaluate " + kExamples + "/fixed_cdpr8.yaml");
  EXPECT_EQ(fixed.code, 0) << fixed.out;
  EXPECT_EQ(Count(fixed.out, "\"wrench_feasible\": true"), 4u) << fixed.out;
  const Result fastkit = RunCli("evaluate " + kExamples + "/fastkit_like.yaml");
  EXPECT_EQ(fastkit.code, 2) << fastkit.out;
  EXPECT_NE(fastkit.out.find("robot.bases[0].cables: 4 cables on mobile base M1 couple"),
            std::string::npos)
      << fastkit.out;
}

}  // namespace
