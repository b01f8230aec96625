// SPDX-License-Identifier: BSD-3-Clause
// Ctrl-C and SIGTERM in every phase of the long commands, as a property: the signal comes at
// moments drawn at random (a fixed seed) over each run, and each time the command exits 130
// within a second and leaves nothing of its run, or had already finished with its own code.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "cli_run.h"

namespace {
namespace fs = std::filesystem;

const std::string kExamples = MCDPR_EXAMPLES_DIR;

// Any staging folder of a run under dir.
bool LeftStaging(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().rfind(".mcdpr-staging", 0) == 0) return true;
  }
  return false;
}

TEST(CliSignals, EveryPhaseStopsWithinASecondAndLeavesNothing) {
  const fs::path dir = ScratchDir("signals");
  const fs::path plan = dir / "plan", out = dir / "out";
  ASSERT_EQ(RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " + plan.string() +
                   " --planner greedy --repairs 0 -q")
                .code,
            3);
  // A 45 MB plan file that takes seconds to parse (and is then refused).
  {
    std::ofstream wide(dir / "wide.json");
    wide << "{\"format\": \"mcdpr-plan/1\", \"x\": [";
    for (int k = 0; k < 2'500'000; ++k) wide << (k ? "," : "") << "[1.5, 2.5, {\"a\": 3}]";
    wide << "]}";
  }
  const std::string s1 = kExamples + "/mopick_scenario1.yaml";
  const std::vector<std::vector<std::string>> commands = {
      {"plan", s1, "-o", out.string(), "--starts", "6"},  // key poses and solves of six starts
      {"plan", s1, "-o", out.string(), "--ipopt-option", "derivative_test=first-order"},
      {"plan", s1, "-o", out.string(), "--init", (dir / "wide.json").string()},
      {"compare", s1, "-o", out.string()},              // three planners, then their folders
      {"simulate", plan.string(), "-o", out.string()},  // the run, then its files
      {"simulate", plan.string(), "-o", out.string(), "--timestep", "0.0001", "--settle", "10"},
      {"workspace", s1, "-o", out.string(), "--resolution", "0.005"},  // the map, its CSV, figure
      // A 46 000 s motion at 1 Hz: its commands and its check.
      {"plan", kExamples + "/mopick_scenario2.yaml", "-o", out.string(), "--planner", "greedy",
       "--repairs", "0", "--dt", "575", "--rate", "1", "--no-plots"},
  };
  std::mt19937 random(20261222);
  std::uniform_real_distribution<double> moment(0.05, 2.5);
  int stopped = 0;
  for (const std::vector<std::string>& args : commands) {
    for (const int signal : {SIGINT, SIGTERM}) {
      const double delay = moment(random);
      int code = 0;
      const double waited = SecondsToStop(args, delay, signal, &code);
      const std::string what = args[0] + " " + args.back() + " at " + std::to_string(delay) + " s";
      if (code == 130) {
        ++stopped;
        EXPECT_LT(waited, 1.0) << what;
        EXPECT_FALSE(fs::exists(out)) << what;
      } else {
        // Done before the signal came: its own verdict, and it was done at once.
        EXPECT_TRUE(code == 0 || code == 2 || code == 3) << what << ": exit " << code;
        EXPECT_LT(waited, 0.2) << what;
      }
      EXPECT_FALSE(LeftStaging(dir)) << what;
      fs::remove_all(out);
    }
  }
  EXPECT_GE(stopped, 12);  // most runs are still going when their signal comes
  fs::remove_all(dir);
}

// A signal while the program is inside one long call into a library that cannot poll (CAMD's
// first ordering of the KKT system of scenario 1 at N = 1473 takes seconds) still ends it within a
// second: the watchdog of apps/interrupt.h, since nothing is on disk before the writing phase.
TEST(CliSignals, ASignalInsideALibraryCallThatDoesNotPollEndsTheRunWithinASecond) {
  const fs::path dir = ScratchDir("signals_library");
  const fs::path out = dir / "out";
  for (const double delay : {0.8, 2.0}) {
    int code = 0;
    const double waited = SecondsToStop({"plan", kExamples + "/mopick_scenario1.yaml", "-o",
                                         out.string(), "--steps", "1473", "--no-plots"},
                                        delay, SIGINT, &code);
    EXPECT_EQ(code, 130) << delay;
    EXPECT_LT(waited, 1.0) << delay;
    EXPECT_FALSE(fs::exists(out)) << delay;
    EXPECT_FALSE(LeftStaging(dir)) << delay;
  }
  fs::remove_all(dir);
}

}  // namespace
