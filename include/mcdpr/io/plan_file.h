// SPDX-License-Identifier: BSD-3-Clause
// The plan file `mcdpr-plan/1` (examples/FORMAT.md): JSON with every node, its exact mu and one
// feasible tension vector, the status, the objective and the solver summary. mcdpr adds
// `planner`, `formulation`, `initial_guess`, `violations` and `solver.message`, and at every node
// of a differential-drive plan its rates (`platform_velocity`, and `wheels`: per base the left and
// right wheel speeds, rad/s, and accelerations, rad/s^2), which define its motion.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mcdpr/planning/plan.h"

namespace mcdpr::io {

nlohmann::json PlanToJson(const Scenario& scenario, const Plan& plan);

// PlanToJson written atomically to `path` (a plan folder's plan.json: written last, it marks the
// folder complete).
void WritePlanJson(const std::string& path, const Scenario& scenario, const Plan& plan);

struct PlanFile {
  std::vector<Eigen::VectorXd> nodes;  // configuration layout, F0, m
  std::vector<DriveNode> drive;        // per node, for a differential-drive plan; else empty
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
PlanFile ReadPlanFile(const std::string& path, int num_bases,
                      const std::function<bool()>& keep_going = {});

// Throws ScenarioError naming both files when the plan names another scenario than `scenario`.
void CheckPlanIsOf(const PlanFile& file, const std::string& plan_path, const Scenario& scenario,
                   const std::string& scenario_path);

}  // namespace mcdpr::io
