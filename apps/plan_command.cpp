// SPDX-License-Identifier: BSD-3-Clause
// mcdpr plan: plans a scenario's task and writes OUTDIR/plan.json with the command files.
#include <iostream>
#include <memory>

#include "commands.h"
#include "interrupt.h"
#include "mcdpr/io/plan_file.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "output_folder.h"
#include "planning_run.h"

namespace mcdpr::cli {
namespace {

struct PlanOptions {
  std::string scenario;
  std::string outdir;
  std::string init;
  std::string planner = "transcription";
  PlanningOptions planning;
};

int RunPlan(const PlanOptions& o) {
  const Scenario scenario = LoadTask(o.scenario, o.planning);
  CheckOutputFolder(o.outdir, "-o");
  PlanningRequest request = MakeRequest(o.planning, PlannerKindOf(o.planner).value());
  PlannerOptions& options = request.options;
  if (!o.init.empty()) {
    io::PlanFile init =
        io::ReadPlanFile(o.init, scenario.robot.num_bases(), [] { return !Interrupted(); });
    io::CheckPlanIsOf(init, o.init, scenario, o.scenario);
    options.warm_start = std::move(init.nodes);
    options.warm_start_drive = std::move(init.drive);
    if (static_cast<int>(options.warm_start->size()) != scenario.task.steps) {
      throw io::ScenarioError(o.init + ": nodes: has " +
                              std::to_string(options.warm_start->size()) +
                              " nodes, the task has N = " + std::to_string(scenario.task.steps));
    }
  }
  const std::unique_ptr<Planner> planner = MakePlanner(request, SolveWithIpopt);
  const RobotModel model = MakeRobotModel(scenario);
  if (const std::optional<Refusal> refusal = planner->RefusalOf(model)) {
    throw io::ScenarioError(o.scenario + ": " + refusal->message);
  }
  const PlanningRun run = RunPlanning(*planner, std::move(request), model, o.planning);
  if (run.interrupted) {
    std::cerr << "interrupted: no plan written\n";
    return kExitInterrupted;
  }
  if (!WritePlanFolder(o.outdir, run, o.scenario, !o.planning.no_plots)) {
    std::cerr << "interrupted: no plan written\n";
    return kExitInterrupted;
  }
  PrintPlanSummary(run.motion);
  return Planned(run.motion.plan.status) ? kExitOk : kExitNotPlanned;
}

}  // namespace

void AddPlanCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Plan the task (direct transcription with IPOPT, or the greedy baseline)");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file")->required();
  cmd->add_option("-o,--output", o->outdir, "Output folder (plan.json)")->required();
  cmd->add_option("--planner", o->planner, "Planner")->check(CLI::IsMember(kPlannerNames));
  cmd->add_option("--init", o->init, "Warm start from an earlier plan.json (transcription)");
  AddPlanningOptions(*cmd, o->planning);
  cmd->callback([o, &run] { run = [o] { return RunPlan(*o); }; });
}

}  // namespace mcdpr::cli
