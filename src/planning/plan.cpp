#include "mcdpr/planning/plan.h"

#include "mcdpr/planning/plan_check.h"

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

Plan MakePlan(const Scenario& s, const WrenchModel& model, std::vector<Eigen::VectorXd> nodes) {
  Plan plan;
  plan.scenario = s.name;
  plan.dt = s.task.dt;
  for (const Eigen::VectorXd& x : nodes) {
    const PoseEvaluation e = model.Evaluate(x);
    plan.margins.push_back(e.margin.value);
    plan.tensions.push_back(e.tension.feasible ? e.tension.tensions : Eigen::VectorXd());
  }
  plan.nodes = std::move(nodes);
  plan.objective = Objective(s, plan.nodes, plan.margins);
  plan.violations = CheckNodes(s, model, plan.nodes);
  return plan;
}

}  // namespace mcdpr
