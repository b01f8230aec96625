// The plan file `mcdpr-plan/1` (examples/FORMAT.md): JSON with every node, its exact mu and one
// feasible tension vector, the status, the objective and the solver summary. mcdpr adds
// `planner`, `initial_guess`, `violations` and `solver.message`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mcdpr/planning/plan.h"

namespace mcdpr::io {

nlohmann::json PlanToJson(const Scenario& scenario, const Plan& plan);

struct PlanFile {
  std::vector<Eigen::VectorXd> nodes;  // configuration layout, F0, m
  double dt = 0;                       // s between nodes
  std::string status;
  std::string scenario;  // its name
  // Reported as read (for summaries), not checked: NaN / -1 / empty when absent or not numbers.
  std::string planner;
  double objective = 0;
  int iterations = -1;
  double solve_time_s = 0;
};

// A plan file's nodes and dt. Throws ScenarioError naming the file and key.
PlanFile ReadPlanFile(const std::string& path, int num_bases);

// Node states of a plan file, for a warm start. Throws ScenarioError naming the file and key.
std::vector<Eigen::VectorXd> ReadPlanNodes(const std::string& path, int num_bases);

}  // namespace mcdpr::io
