// SPDX-License-Identifier: BSD-3-Clause
// What `mcdpr plan` and `mcdpr compare` share: the planning options, the planners by name, the
// run with progress and Ctrl-C, the output folder of one plan and its summary line.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/orchestration/planning_request.h"
#include "mcdpr/planning/planner.h"

namespace mcdpr::cli {

inline const std::vector<std::string> kPlannerNames = {ToString(PlannerKind::kTranscription),
                                                       ToString(PlannerKind::kGreedy)};

// What `mcdpr compare` sets side by side: the transcription of each formulation and the greedy
// planner, each under the name of its folder.
struct ComparedPlanner {
  std::string name;
  PlannerKind planner;
  Formulation formulation;
};
inline const std::vector<ComparedPlanner> kComparedPlanners = {
    {"drive", PlannerKind::kTranscription, Formulation::kDrive},
    {"paper", PlannerKind::kTranscription, Formulation::kPaper},
    {"greedy", PlannerKind::kGreedy, Formulation::kDrive}};

struct PlanningOptions {
  int steps = 0;
  double dt = 0;
  double k1 = -1, k2 = -1;
  double tolerance = 1e-8;
  int max_iterations = 3000;
  double time_limit = 0;
  bool quiet = false;
  double rate = kDefaultSampleRate;
  int refinements = kDefaultRefinements;
  int repairs = kDefaultRepairs;
  std::string hessian;  // empty: the formulation's
  std::vector<std::string> ipopt_options;
  bool verbose = false;
  bool no_plots = false;
  std::string tipping_heading;  // empty: the scenario's
  std::string formulation = "drive";
  int starts = 0;   // 0: the formulation's DefaultStarts
  int threads = 0;  // 0: the cores available
};

// Registers the options above on a subcommand.
void AddPlanningOptions(CLI::App& cmd, PlanningOptions& o);

// The scenario file with the command-line overrides (steps, dt, weights), validated again.
Scenario LoadTask(const std::string& path, const PlanningOptions& o);

// The request of the options for one planner (the formulation: the options' own unless given),
// validated (throws UsageError naming the flag, or a malformed or rejected IPOPT option).
PlanningRequest MakeRequest(const PlanningOptions& o, PlannerKind planner,
                            std::optional<Formulation> formulation = std::nullopt);

struct PlanningRun {
  MotionPlan motion;
  double wall_time_s = 0;  // the whole run: every solve, repair and motion check
  bool interrupted = false;
};

// Plans with progress lines on stderr (prefixed by `label` when not empty) unless quiet; SIGINT
// and SIGTERM stop the solver and mark the run interrupted.
PlanningRun RunPlanning(const Planner& planner, PlanningRequest request, const RobotModel& task,
                        const PlanningOptions& o, const std::string& label = "");

// Writes trajectory.csv, wheels.csv, cables.csv, scenario.yaml (a copy of the scenario file, so
// that the folder is all `mcdpr simulate` needs), the figures (when `plots`), report.html and,
// last, plan.json into dir (created), whole or not at all (report::WritePlanFolder). Returns
// false after a Ctrl-C: nothing of the run is written.
bool WritePlanFolder(const std::string& dir, const PlanningRun& run,
                     const std::string& scenario_file, bool plots);

// One summary line on stdout, the violations and warnings on stderr.
void PrintPlanSummary(const MotionPlan& motion, const std::string& label = "");

}  // namespace mcdpr::cli
