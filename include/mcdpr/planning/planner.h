// The planner interface (after OMPL's base::Planner): every planner takes a scenario and returns
// a Plan, so a second planner (the greedy baseline) stands beside the direct transcription.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mcdpr/nlp/solver.h"
#include "mcdpr/planning/plan.h"

namespace mcdpr {

struct PlannerOptions {
  SolverOptions solver;
  // Start from these node states (N of them, e.g. an earlier plan) instead of the built-in guess.
  std::optional<std::vector<Eigen::VectorXd>> warm_start;
  // Progress of the main solve (iteration, objective, violation); return false to stop.
  std::function<bool(const IterationInfo&)> on_iteration;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Plans the scenario's task. Never throws for an infeasible task: the status says so.
  virtual Plan Solve(const Scenario& scenario, const PlannerOptions& options) const = 0;
};

}  // namespace mcdpr
