// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/plan.h"

#include <cmath>
#include <limits>

#include "../common/format.h"
#include "mcdpr/planning/plan_check.h"
#include "mcdpr/wrench/traction.h"

namespace mcdpr {

std::string ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOptimal:
      return "optimal";
    case PlanStatus::kFeasible:
      return "feasible";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kFailed:
      return "failed";
  }
  return "failed";
}

std::string ToString(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::kStart:
      return "start";
    case ViolationKind::kWaypoint:
      return "waypoint";
    case ViolationKind::kSteps:
      return "steps";
    case ViolationKind::kFloor:
      return "floor";
    case ViolationKind::kPlatformZ:
      return "platform_z";
    case ViolationKind::kCableLength:
      return "cable_length";
    case ViolationKind::kBaseDistance:
      return "base_distance";
    case ViolationKind::kClearance:
      return "clearance";
    case ViolationKind::kTipping:
      return "tipping";
    case ViolationKind::kCapacityMargin:
      return "capacity_margin";
    case ViolationKind::kTension:
      return "tension";
    case ViolationKind::kSpeed:
      return "speed";
    case ViolationKind::kTracking:
      return "tracking";
    case ViolationKind::kCableCrossing:
      return "cable_crossing";
    case ViolationKind::kTraction:
      return "traction";
    case ViolationKind::kWheelAcceleration:
      return "wheel_acceleration";
  }
  return "unknown";
}

double Objective(const Scenario& s, const std::vector<Eigen::VectorXd>& nodes,
                 const std::vector<double>& margins) {
  double margin_sum = 0, motion = 0;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    margin_sum += margins[i];
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      motion +=
          (Config::BaseOf(nodes[i], j) - nodes[i - 1].segment<2>(Config::Base(j))).squaredNorm();
    }
  }
  return -s.planner.weight_capacity_margin * margin_sum + s.planner.weight_base_motion * motion;
}

std::vector<Violation> TractionWarnings(const Scenario& s, const Plan& plan) {
  std::vector<Violation> out;
  for (std::size_t i = 0; i < plan.traction.size(); ++i) {
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      const double need = plan.traction[i][j], has = s.robot.bases[j].wheel_friction;
      if (!(need > has)) continue;
      out.push_back(
          {static_cast<int>(i) + 1, ViolationKind::kTraction,
           std::isfinite(need) ? need - has : std::numeric_limits<double>::infinity(),
           "step " + std::to_string(i + 1) + ": base " + s.robot.bases[j].name +
               (std::isfinite(need) ? " needs a wheel friction of " + detail::FormatNumber(need, 3)
                                    : " tips whatever the wheel friction") +
               " to hold still, above its wheel_friction " + detail::FormatNumber(has, 3),
           -1, Config::Base(j)});
    }
  }
  return out;
}

Plan MakePlan(const Scenario& s, const WrenchModel& model, std::vector<Eigen::VectorXd> nodes) {
  Plan plan;
  plan.scenario = s.name;
  plan.dt = s.task.dt;
  for (const Eigen::VectorXd& x : nodes) {
    const PoseEvaluation e = model.Evaluate(x);
    plan.margins.push_back(e.margin.value);
    plan.tensions.push_back(e.tension.feasible ? e.tension.tensions : Eigen::VectorXd());
    std::vector<double>& need =
        plan.traction.emplace_back(s.robot.num_bases(), std::numeric_limits<double>::quiet_NaN());
    if (!e.tension.feasible) continue;
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      // The cable pulls its base toward the platform: along -u_j.
      const Eigen::Vector3d force = -e.tension.tensions[j] * e.cables[j].direction;
      need[j] = LeastWheelFriction(s.robot.bases[j], s.robot.gravity, x[Config::Heading(j)], force)
                    .friction;
    }
  }
  plan.nodes = std::move(nodes);
  plan.objective = Objective(s, plan.nodes, plan.margins);
  plan.violations = CheckNodes(s, model, plan.nodes);
  return plan;
}

}  // namespace mcdpr
