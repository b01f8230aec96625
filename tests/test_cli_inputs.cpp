// SPDX-License-Identifier: BSD-3-Clause
// Input the commands refuse with exit 2 and a message naming the file, the key and the problem:
// magnitudes beyond the scenario files' limits in configuration rows, plan files nested past any
// plan, and plans of another task (a base's start moved since).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"

namespace {
namespace fs = std::filesystem;

const std::string kExamples = MCDPR_EXAMPLES_DIR;

fs::path Scratch(const std::string& name) { return ScratchDir("inputs-" + name); }

void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void ExpectRefused(const std::string& args, const std::string& expected) {
  const Result r = RunCli(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(expected), std::string::npos) << args << "\n" << r.out;
}

// The same limits as the scenario files (1e4 m, 1e3 rad), with the column's name.
TEST(CliInputs, ConfigurationRowsBeyondTheScenarioLimitsAreRefused) {
  const fs::path dir = Scratch("magnitudes");
  const std::string s1 = kExamples + "/mopick_scenario1.yaml";
  Write(dir / "coordinate.csv", "1.2,2.0,1.0,0.4,1.2,2.0,1e300,2.0,2.8,0.4,2.8\n");
  Write(dir / "heading.csv", "1.2,2.0,1.0,0.4,1.2,0,2.0,1.2,0,2.0,2.8,-1e300,0.4,2.8,0\n");
  ExpectRefused("evaluate " + s1 + " --configs " + (dir / "coordinate.csv").string(),
                "coordinate.csv:1: b2y: 1e+300 is beyond the limit of 10000 m");
  ExpectRefused("evaluate " + s1 + " --configs " + (dir / "heading.csv").string(),
                "heading.csv:1: b3 heading: -1e+300 is beyond the limit of 1000 rad");
  fs::remove_all(dir);
}

// A plan file is a few levels deep: a deeper one is refused at once, not parsed for seconds.
TEST(CliInputs, APlanFileNestedPastAnyPlanIsRefusedAtOnce) {
  const fs::path dir = Scratch("nested");
  const int depth = 1'000'000;
  Write(dir / "nested.json", "{\"format\": \"mcdpr-plan/1\", \"nodes\": " +
                                 std::string(depth, '[') + std::string(depth, ']') + "}");
  ExpectRefused("plan " + kExamples + "/mopick_scenario1.yaml -o " + (dir / "out").string() +
                    " --init " + (dir / "nested.json").string(),
                "nested.json: nested more than 16 levels deep: not a plan file");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// A plan starts where its task starts: after a base's start is moved in the scenario, the plan
// is of another task for simulate (its own folder's scenario.yaml), workspace --bases and --init.
TEST(CliInputs, APlanOfAnotherStartIsRefusedByEveryCommand) {
  const fs::path dir = Scratch("other-start");
  const fs::path plan = dir / "plan";
  ASSERT_EQ(RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " + plan.string() +
                   " --planner greedy --repairs 0 -q --no-plots")
                .code,
            3);
  std::string text = Read(plan / "scenario.yaml");
  const std::string from = "start: [0.3, 0.7]", to = "start: [0.36, 0.7]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), to);
  Write(dir / "moved.yaml", text);
  const std::string expected = "nodes[0]: 0.06 m from base M1's start in ";
  ExpectRefused("plan " + (dir / "moved.yaml").string() + " -o " + (dir / "out").string() +
                    " --init " + plan.string() + "/plan.json",
                expected);
  ExpectRefused("workspace " + (dir / "moved.yaml").string() + " -o " + (dir / "out").string() +
                    " --bases " + plan.string() + ":2",
                expected);
#ifdef MCDPR_WITH_SIMULATION
  fs::copy_file(dir / "moved.yaml", plan / "scenario.yaml", fs::copy_options::overwrite_existing);
  ExpectRefused("simulate " + plan.string() + " -o " + (dir / "out").string(), expected);
#endif
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace

// A word that is no command is named with the commands there are; a number out of a flag's range
// is told with the range in short (CLI11's own message printed 300 digits for an open bound); two
// replanning flags that contradict each other are both named.
TEST(CliInputs, UnknownCommandsAndOutOfRangeFlagsAreNamed) {
  const fs::path dir = Scratch("flags");
  ExpectRefused("frobnicate", "'frobnicate' is no mcdpr command; the commands are evaluate, plan");
  const Result version = RunCli("--version");
  EXPECT_EQ(version.code, 0) << version.out;
  EXPECT_EQ(version.out.rfind("mcdpr 0.", 0), 0u) << version.out;
  const std::string s1 = kExamples + "/mopick_scenario1.yaml";
  const Result k1 = RunCli("plan " + s1 + " -o " + (dir / "out").string() + " --k1 -1");
  EXPECT_EQ(k1.code, 2) << k1.out;
  EXPECT_NE(k1.out.find("--k1: must be >= 0, got -1"), std::string::npos) << k1.out;
  EXPECT_LT(k1.out.size(), 200u) << k1.out;
#ifdef MCDPR_WITH_SIMULATION
  ASSERT_EQ(RunCli("plan " + s1 + " -o " + (dir / "plan").string() + " -q --no-plots").code, 0);
  ExpectRefused("simulate " + (dir / "plan").string() + " -o " + (dir / "out").string() +
                    " --replan --horizon 0.1",
                "--horizon 0.100: must be at least --period 0.500");
#endif
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// A task the precheck refuses prints what blocks it and no more: not the violations of the
// unsolved guess at its nodes or between them (a hundred lines that buried the reason).
TEST(CliInputs, ATaskThePrecheckRefusesPrintsOnlyWhatBlocksIt) {
  const fs::path dir = Scratch("refused");
  std::string text = Read(kExamples + "/mopick_scenario1.yaml");
  text.replace(text.find("tension_max: 15.0"), 17, "tension_max: 5.0");
  Write(dir / "weak.yaml", text);
  const Result r = RunCli("plan " + (dir / "weak.yaml").string() + " -o " + (dir / "out").string() +
                          " --no-plots");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("violated: step 1 (the start): capacity margin -2.81 N < zero 0 N\n"
                       "no solve ran: the task fails the test above before any planning"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("between nodes"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3) << r.out;
  fs::remove_all(dir);
}
