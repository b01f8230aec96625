// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/planner.h"

namespace mcdpr {

std::optional<Refusal> Planner::RefusalOf(const Scenario& scenario) const {
  return RefusalOf(MakeRobotModel(scenario));
}

Plan Planner::Solve(const Scenario& scenario, const PlannerOptions& options) const {
  return Solve(MakeRobotModel(scenario), options);
}

}  // namespace mcdpr
