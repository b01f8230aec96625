// SPDX-License-Identifier: BSD-3-Clause
// One planning request: which planner, its options and the motion's, with their limits and
// their validation in one place, so that the program's flags and the Python module's arguments
// take the same values and refuse the same ones.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "mcdpr/common/validation_issue.h"
#include "mcdpr/nlp/solver.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/planning/planner.h"
#include "mcdpr/planning/transcription_planner.h"

namespace mcdpr {

enum class PlannerKind {
  kTranscription,  // all nodes at once by IPOPT (transcription_planner.h)
  kGreedy,         // the paper's greedy baseline (greedy_planner.h)
};
std::string ToString(PlannerKind kind);  // "transcription", "greedy"
// The kind or formulation of a name as the program and the Python module spell it; none for
// any other name.
std::optional<PlannerKind> PlannerKindOf(std::string_view name);
std::optional<Formulation> FormulationOf(std::string_view name);  // "drive", "paper"

// The ranges a request's options are held to.
struct RequestLimits {
  static constexpr int kMaxStarts = 64;
  static constexpr int kMaxThreads = 1024;
  static constexpr int kMaxIterations = 1000000;
  static constexpr int kMaxRepairs = 50;
  static constexpr int kMaxRefinements = 4;
  static constexpr double kMinRate = 1.0, kMaxRate = 10000.0;  // Hz
};

struct PlanningRequest {
  PlannerKind planner = PlannerKind::kTranscription;
  Formulation formulation = Formulation::kDrive;  // of the transcription
  PlannerOptions options;                   // the solver's settings, starts, threads, callbacks
  double sample_rate = kDefaultSampleRate;  // Hz, of the motion and its commands
  int max_refinements = kDefaultRefinements;
  int max_repairs = kDefaultRepairs;

  // Each value out of its range, named by its field: `starts`, `threads`, `sample_rate`,
  // `max_repairs`, `max_refinements`, `solver.tolerance`, `solver.max_iterations`,
  // `solver.time_limit_s`, ... (the solver's own issues under `solver.`).
  ValidationIssues Validate() const;
};

// The planner the request names, solving with `solver`.
std::unique_ptr<Planner> MakePlanner(const PlanningRequest& request, NlpSolver solver);

// PlanMotion of the scenario by `planner` (MakePlanner's, whose RefusalOf the caller may ask
// first) with the request's options. Throws std::invalid_argument with the first issue of an
// invalid request.
MotionPlan PlanMotion(const Planner& planner, const PlanningRequest& request,
                      const RobotModel& model);

}  // namespace mcdpr
