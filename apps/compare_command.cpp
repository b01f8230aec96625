// SPDX-License-Identifier: BSD-3-Clause
// mcdpr compare: plans the task with every planner and compares the plans (Fig. 5 of the paper).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "interrupt.h"
#include "mcdpr/io/atomic_file.h"
#include "mcdpr/io/compare_csv.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/io/staged_folder.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "output_folder.h"
#include "planning_run.h"
#include "report_run.h"
#ifdef MCDPR_WITH_PLOTS
#include "mcdpr/plotting/figures.h"
#endif

namespace mcdpr::cli {
namespace {

struct CompareOptions {
  std::string scenario;
  std::string outdir;
  PlanningOptions planning;
};

// The comparison as a table, one column per planner (the first row: the planners' names).
std::vector<std::vector<std::string>> ComparisonTable(const Robot& robot,
                                                      const std::vector<io::ComparedPlan>& plans) {
  std::vector<std::vector<std::string>> table;
  const auto row = [&](const std::string& label, auto&& value) {
    table.push_back({label});
    for (const io::ComparedPlan& c : plans) table.back().push_back(value(c));
  };
  row("", [](const io::ComparedPlan& c) { return c.planner; });
  row("status", [](const io::ComparedPlan& c) { return ToString(c.plan->status); });
  row("objective (Eq. 13)", [](const io::ComparedPlan& c) { return Number(c.plan->objective, 4); });
  row("sum mu (N)", [](const io::ComparedPlan& c) { return Number(c.metrics.sum_margin, 3); });
  row("min mu (N)", [](const io::ComparedPlan& c) { return Number(c.metrics.min_margin, 4); });
  row("mean mu (N)", [](const io::ComparedPlan& c) { return Number(c.metrics.mean_margin, 4); });
  row("platform path (m)",
      [](const io::ComparedPlan& c) { return Number(c.metrics.platform_length, 3); });
  for (std::size_t j = 0; j < robot.bases.size(); ++j) {
    row("base " + robot.bases[j].name + " path (m)",
        [&](const io::ComparedPlan& c) { return Number(c.metrics.base_length[j], 3); });
  }
  row("bases' path, total (m)",
      [](const io::ComparedPlan& c) { return Number(c.metrics.base_total, 3); });
  row("largest wheel accel. (rad/s^2)",
      [](const io::ComparedPlan& c) { return Number(c.max_wheel_acceleration, 4); });
  row("repairs", [](const io::ComparedPlan& c) { return std::to_string(c.plan->repairs); });
  row("wall time (s)", [](const io::ComparedPlan& c) { return Number(c.wall_time_s, 3); });
  return table;
}

void PrintTable(const std::vector<std::vector<std::string>>& table) {
  for (const std::vector<std::string>& row : table) {
    std::printf("%-24s", row[0].c_str());
    for (std::size_t k = 1; k < row.size(); ++k) std::printf(" %16s", row[k].c_str());
    std::printf("\n");
  }
}

// The page of the comparison: the table, Fig. 5, links to each plan's page and the CSV files.
io::Report CompareReport(const std::string& dir, const Scenario& scenario,
                         const std::vector<io::ComparedPlan>& plans,
                         const std::vector<PlanningRun>& runs, bool plots) {
  io::Report r;
  std::vector<ReplayTrack> tracks;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    tracks.push_back(PlannedTrack(plans[k].planner, runs[k].motion));
  }
  r.replay_scene = ReplayScene(scenario, tracks, plots);
  r.title = scenario.name + ": planners compared";
  bool all = true;
  for (const io::ComparedPlan& c : plans) {
    all = all && Planned(c.plan->status);
    r.links.push_back({c.planner + " plan", c.planner + "/" + kReportFile});
  }
  r.status = all ? "every planner planned" : "a planner did not plan";
  r.good = all;
  r.table = ComparisonTable(scenario.robot, plans);
  r.links.push_back({"compare.csv", "compare.csv"});
  r.links.push_back({"path_length.csv", "path_length.csv"});
#ifdef MCDPR_WITH_PLOTS
  if (plots) {
    std::vector<plot::ComparedMetrics> series;
    for (const io::ComparedPlan& c : plans) series.push_back({c.planner, c.metrics});
    plot::PlotComparison(scenario, series, (std::filesystem::path(dir) / "comparison").string());
    r.figures.push_back(
        FigureOf(dir, "comparison", "Cumulative path length of the bases (Fig. 5)"));
  }
#else
  (void)plots;
#endif
  return r;
}

int RunCompare(const CompareOptions& o) {
  const Scenario scenario = LoadTask(o.scenario, o.planning);
  CheckOutputFolder(o.outdir, "-o");
  const RobotModel model = MakeRobotModel(scenario);
  // Every planner's refusal before any of them plans.
  std::vector<PlanningRequest> requests;
  std::vector<std::unique_ptr<Planner>> planners;
  for (const ComparedPlanner& c : kComparedPlanners) {
    requests.push_back(MakeRequest(o.planning, c.planner, c.formulation));
    planners.push_back(MakePlanner(requests.back(), SolveWithIpopt));
    if (const std::optional<Refusal> refusal = planners.back()->RefusalOf(model)) {
      throw io::ScenarioError(o.scenario + ": " + refusal->message);
    }
  }
  std::vector<PlanningRun> runs;
  for (std::size_t k = 0; k < planners.size(); ++k) {
    const ComparedPlanner& c = kComparedPlanners[k];
    runs.push_back(RunPlanning(*planners[k], requests[k], model, o.planning, c.name));
    if (runs.back().interrupted) {
      std::cerr << "interrupted: nothing written\n";
      return kExitInterrupted;
    }
  }
  std::vector<io::ComparedPlan> compared;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Plan& plan = runs[k].motion.plan;
    compared.push_back({kComparedPlanners[k].name, &plan,
                        MeasurePlan(plan, scenario.robot.num_bases()), runs[k].wall_time_s,
                        LargestWheelAcceleration(runs[k].motion.commands)});
  }
  const std::string scenario_text = io::ReadScenarioFile(o.scenario);
  std::vector<std::string> earlier = FigureFiles(kCompareFigures);
  earlier.insert(earlier.begin(), {"compare.csv", "path_length.csv", kReportFile});
  for (const ComparedPlanner& c : kComparedPlanners) {
    for (const std::string& f : report::PlanFolderFiles()) earlier.push_back(c.name + "/" + f);
  }
  const WritingPhase writing;
  const bool complete = io::WriteWhole(o.outdir, earlier, [&](const std::string& staging) {
    const std::filesystem::path dir(staging);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const report::PlanFolderOptions folder = {!o.planning.no_plots, runs[k].wall_time_s,
                                                [] { return !Interrupted(); }};
      const std::string name = kComparedPlanners[k].name;
      if (!report::WritePlanFiles((dir / name).string(), runs[k].motion, scenario_text, folder))
        return false;
    }
    io::WriteFileAtomically((dir / "path_length.csv").string(),
                            io::PathLengthCsv(scenario.robot, scenario.task.dt, compared));
    WriteReport(staging, CompareReport(staging, scenario, compared, runs, !o.planning.no_plots));
    io::WriteFileAtomically((dir / "compare.csv").string(),
                            io::CompareCsv(scenario.robot, compared));
    return !Interrupted();
  });
  if (!complete) {
    std::cerr << "interrupted: nothing written\n";
    return kExitInterrupted;
  }
  for (const PlanningRun& run : runs) PrintPlanSummary(run.motion, run.motion.plan.planner);
  PrintTable(ComparisonTable(scenario.robot, compared));
  // The comparison is the result: each plan's status, violations included, is in the table and
  // in its folder.
  return kExitOk;
}

}  // namespace

void AddCompareCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Plan with both formulations of the direct transcription and the greedy baseline; compare "
      "mu, path lengths and wheel accelerations");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file")->required();
  cmd->add_option("-o,--output", o->outdir,
                  "Output folder (compare.csv, path_length.csv, one plan folder per planner)")
      ->required();
  // The planners' own nodes are compared, as in the paper: no repairs unless asked for.
  o->planning.repairs = 0;
  AddPlanningOptions(*cmd, o->planning);
  cmd->callback([o, &run] { run = [o] { return RunCompare(*o); }; });
}

}  // namespace mcdpr::cli
