#include "mcdpr/trajectory/motion_planning.h"

#include "mcdpr/model/resample.h"

namespace mcdpr {

MotionPlan ProfilePlan(const Scenario& scenario, Plan plan, double sample_rate) {
  MotionPlan out{scenario, std::move(plan), {}, {}};
  const WrenchModel model = WrenchModelOf(scenario);
  const MotionProfile profile(out.plan.nodes, scenario.task.dt);
  out.samples = profile.Sample(sample_rate);
  out.commands = MakeCommands(scenario, model, out.samples);
  const MotionCheck check = CheckMotion(scenario, model, out.samples, out.commands);
  out.plan.motion_checked = true;
  out.plan.motion_violations = check.violations;
  out.plan.warnings = check.warnings;
  return out;
}

MotionPlan PlanMotion(const Planner& planner, const Scenario& scenario,
                      const PlannerOptions& options, double sample_rate, int max_refinements) {
  Scenario task = scenario;
  PlannerOptions opts = options;
  for (int refinement = 0;; ++refinement) {
    Plan plan = planner.Solve(task, opts);
    plan.refinements = refinement;
    const bool nodes_ok = Planned(plan.status);
    MotionPlan out = ProfilePlan(task, std::move(plan), sample_rate);
    if (!nodes_ok || out.plan.motion_violations.empty() || refinement == max_refinements) {
      return out;
    }
    // Twice as fine, warm-started from the motion at the new node times.
    const MotionProfile profile(out.plan.nodes, task.task.dt);
    task = Resampled(task, 2 * (task.task.steps - 1) + 1, task.task.dt / 2);
    std::vector<Eigen::VectorXd> start;
    for (int i = 0; i < task.task.steps; ++i) start.push_back(profile.At(i * task.task.dt).x);
    opts.warm_start = start;
  }
}

}  // namespace mcdpr
