// SPDX-License-Identifier: BSD-3-Clause
// The planner interface (after OMPL's base::Planner): every planner takes a scenario and returns
// a Plan, so a second planner (the greedy baseline) stands beside the direct transcription.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mcdpr/nlp/solver.h"
#include "mcdpr/planning/plan.h"
#include "mcdpr/planning/robot_model.h"

namespace mcdpr {

// Per-node tightening of the task's bounds, so that the continuous motion through the nodes keeps
// them too (see PlanMotion). Empty vectors leave the bounds as they are; otherwise each holds one
// entry per node (N of them) of the configuration's size (speed, bound) or of p (clearance).
struct Tightening {
  std::vector<Eigen::VectorXd> speed_scale;       // factor in (0, 1] on max_speed per component
  std::vector<Eigen::VectorXd> bound_margin;      // m inside the floor and platform_z bounds
  std::vector<Eigen::VectorXd> clearance_margin;  // m of extra clearance per base
  // Task times, s, at which the differential-drive formulation adds a point where every pose
  // constraint holds (the refinement of motion_planning.h); the paper's formulation has no
  // motion between its nodes to hold them on.
  std::vector<double> check_times;
  bool empty() const {
    return speed_scale.empty() && bound_margin.empty() && clearance_margin.empty() &&
           check_times.empty();
  }
};

// Why a planner refuses a task before planning, and the scenario key that decides it.
enum class RefusalReason {
  kTooManyBases,  // the transcription: more than kMaxPlannerBases (robot.bases)
  kTooLarge,      // the transcription: an NLP above kMaxJacobianNonzeros (task.steps)
  kTooMuchWork,   // the greedy walk: N p^2 above kMaxGreedyWork (task.steps, robot.bases)
};

struct Refusal {
  RefusalReason reason;
  std::string message;  // "task.steps: N = 5000 with 4 bases makes an NLP of ..."
};

struct PlannerOptions {
  SolverOptions solver;
  Tightening tightening;
  // Start from these node states (N of them, e.g. an earlier plan) instead of the built-in guess.
  std::optional<std::vector<Eigen::VectorXd>> warm_start;
  // With a warm start: the rates of a differential-drive plan (Plan::drive), or empty.
  std::vector<DriveNode> warm_start_drive;
  // With a warm start: the multipliers of the solve that gave it (Plan::multipliers), when its
  // NLP had the same sets and blocks, or those with points added at their ends (a repair's);
  // else empty.
  Multipliers warm_start_multipliers;
  // Progress of the main solve (iteration, objective, violation); return false to stop. Not
  // called when several starts run at once.
  std::function<bool(const IterationInfo&)> on_iteration;
  // Without a warm start: solve from this many initial guesses (initial_guess.h's variants) and
  // keep the best plan that holds every constraint (the lowest objective; the lowest start on a
  // tie), on up to `threads` threads; the threads the starts leave free evaluate the starts'
  // NLPs (nlp/parallel.h). The plan does not depend on `threads`. starts 0: the planner's
  // default (DefaultStarts of its formulation); threads 0: the cores available.
  int starts = 0;
  int threads = 1;
  // Called as each start ends, from the thread that solved it (so it must be thread-safe).
  std::function<void(const StartSummary&)> on_start;
  // Asked during every solve (the initial guess's too) and between them; false stops the planner
  // as soon as it can (the plan is then `failed`). Empty: never stop. Asked from every thread
  // the starts run on, so it must be thread-safe.
  std::function<bool()> keep_going;
  bool stopped() const { return keep_going && !keep_going(); }
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Whether its plans constrain the motion between the nodes (Plan::drive), so that no end ramp
  // is needed before the first repair.
  virtual bool PlansTheMotion() const { return false; }
  // Why it will not plan the model's scenario (a size above its limits), before any work; none:
  // it will.
  virtual std::optional<Refusal> RefusalOf(const RobotModel&) const { return std::nullopt; }
  // Plans the task of the model's scenario. Never throws for an infeasible task: the status says
  // so.
  virtual Plan Solve(const RobotModel& model, const PlannerOptions& options) const = 0;

  // The same of a scenario whose model is built here (MakeRobotModel).
  std::optional<Refusal> RefusalOf(const Scenario& scenario) const;
  Plan Solve(const Scenario& scenario, const PlannerOptions& options) const;
};

}  // namespace mcdpr
