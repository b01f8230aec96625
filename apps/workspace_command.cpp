// SPDX-License-Identifier: BSD-3-Clause
// mcdpr workspace: the wrench-feasible workspace of the platform for fixed bases, as a heat map
// of mu over the floor at one height, with the grid as CSV.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "flag_checks.h"
#include "interrupt.h"
#include "mcdpr/io/atomic_file.h"
#include "mcdpr/io/plan_file.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/io/staged_folder.h"
#include "mcdpr/io/workspace_csv.h"
#include "mcdpr/model/validation.h"
#include "mcdpr/wrench/workspace_map.h"
#include "output_folder.h"
#include "report_run.h"
#ifdef MCDPR_WITH_PLOTS
#include "mcdpr/plotting/figures.h"
#endif

namespace mcdpr::cli {
namespace {

struct WorkspaceOptions {
  std::string scenario;
  std::string outdir;
  std::string bases = "start";
  double z = std::nan("");
  double resolution = 0.02;
  bool no_plots = false;
};

// The base positions named by --bases: the scenario's start, or node STEP of a plan file
// (PLAN may be the plan folder).
Eigen::VectorXd BasePositions(const Scenario& s, const std::string& scenario_file,
                              const std::string& spec) {
  const int p = s.robot.num_bases();
  if (spec == "start") return StartState(s);
  const std::size_t colon = spec.rfind(':');
  int step = 0;
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size()) {
    throw UsageError("--bases: expected 'start' or PLAN:STEP, got '" + spec + "'");
  }
  try {
    std::size_t used = 0;
    step = std::stoi(spec.substr(colon + 1), &used);
    if (used != spec.size() - colon - 1) throw std::invalid_argument("trailing characters");
  } catch (const std::exception&) {
    throw UsageError("--bases: '" + spec.substr(colon + 1) + "' is not a step number");
  }
  std::filesystem::path plan(spec.substr(0, colon));
  if (std::filesystem::is_directory(plan)) plan /= "plan.json";
  const io::PlanFile file = io::ReadPlanFile(plan.string(), p, [] { return !Interrupted(); });
  io::CheckPlanIsOf(file, plan.string(), s, scenario_file);
  if (step < 1 || step > static_cast<int>(file.nodes.size())) {
    throw UsageError("--bases: " + plan.string() + " has steps 1 to " +
                     std::to_string(file.nodes.size()) + ", not " + std::to_string(step));
  }
  return file.nodes[step - 1];
}

int RunWorkspace(const WorkspaceOptions& o) {
  const Scenario scenario = io::LoadScenarioFile(o.scenario);
  CheckOutputFolder(o.outdir, "-o");
  const Eigen::VectorXd bases = BasePositions(scenario, o.scenario, o.bases);
  // The map and its CSV text (4 million points at most: seconds each) stop on Ctrl-C, before
  // anything is written.
  const auto keep_going = [] { return !Interrupted(); };
  const double z = std::isnan(o.z) ? scenario.task.start.z() : o.z;
  const auto begin = std::chrono::steady_clock::now();
  WorkspaceGrid grid;
  const WrenchModel model = WrenchModelOf(scenario);
  try {
    grid = MapWorkspace(model, bases, z, scenario.environment.floor_min,
                        scenario.environment.floor_max, o.resolution, keep_going);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--resolution " + Number(o.resolution, 4) + ": " + e.what());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const std::string csv = Interrupted() ? "" : io::WorkspaceCsv(grid, keep_going);
  if (Interrupted()) {
    std::cerr << "interrupted: nothing written\n";
    return kExitInterrupted;
  }
  const long points = static_cast<long>(grid.margin.size());
  long feasible = 0;
  Eigen::Index bi = 0, bk = 0;
  const double best = grid.margin.maxCoeff(&bi, &bk);
  for (Eigen::Index i = 0; i < grid.margin.size(); ++i) feasible += grid.margin.data()[i] >= 0;
  const double share = 100.0 * static_cast<double>(feasible) / static_cast<double>(points);

  std::vector<std::string> earlier = FigureFiles({"workspace"});
  earlier.insert(earlier.begin(), {"workspace.csv", kReportFile});
  io::Report report;
  report.title = scenario.name + ": wrench-feasible workspace";
  report.status = Number(share, 1) + " % of the grid wrench feasible";
  report.good = feasible > 0;
  report.summary = {
      {"bases", o.bases},
      {"platform height z (m)", Number(z, 3)},
      {"resolution (m)", Number(o.resolution, 4)},
      {"grid", std::to_string(grid.xs.size()) + " x " + std::to_string(grid.ys.size())},
      {"points with mu >= 0", std::to_string(feasible) + " of " + std::to_string(points)},
      {"max mu (N)", Number(best, 4)},
      {"at (x, y) (m)", Number(grid.xs[bi], 3) + ", " + Number(grid.ys[bk], 3)},
      {"computed in (s)", Number(seconds, 3)}};
  report.links = {{"workspace.csv", "workspace.csv"}};
  const WritingPhase writing;
  const bool complete = io::WriteWhole(o.outdir, earlier, [&](const std::string& staging) {
    const std::filesystem::path dir(staging);
#ifdef MCDPR_WITH_PLOTS
    if (!o.no_plots) {
      plot::PlotWorkspace(scenario, grid, (dir / "workspace").string());
      report.figures.push_back(
          FigureOf(staging, "workspace", "Capacity margin mu of the platform over the floor"));
    }
#endif
    WriteReport(staging, report);
    io::WriteFileAtomically((dir / "workspace.csv").string(), csv);
    return !Interrupted();
  });
  if (!complete) {
    std::cerr << "interrupted: nothing written\n";
    return kExitInterrupted;
  }
  std::printf(
      "%s: workspace at z = %.3f m, %ld x %ld points, %.1f %% wrench feasible, max mu %.4f N at "
      "(%.3f, %.3f) m; %.3f s\n",
      scenario.name.c_str(), z, static_cast<long>(grid.xs.size()),
      static_cast<long>(grid.ys.size()), share, best, grid.xs[bi], grid.ys[bk], seconds);
  return kExitOk;
}

}  // namespace

void AddWorkspaceCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<WorkspaceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "workspace",
      "Map mu of the platform over the floor for fixed bases (workspace.csv, heat map)");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file")->required();
  cmd->add_option("-o,--output", o->outdir, "Output folder (workspace.csv, workspace.png/svg)")
      ->required();
  cmd->add_option("--bases", o->bases,
                  "Base positions: 'start' (the scenario's) or PLAN:STEP (a plan.json or plan "
                  "folder and a 1-based node)");
  cmd->add_option("--z", o->z, "Platform height, m (default: the task's start height)")
      ->check(kFiniteNumber)
      ->check(InRange(-kMaxLength, kMaxLength));
  cmd->add_option("--resolution", o->resolution, "Grid spacing, m")
      ->check(kFiniteNumber)
      ->check(kPositive);
  AddNoPlotsFlag(*cmd, o->no_plots);
  cmd->callback([o, &run] { run = [o] { return RunWorkspace(*o); }; });
}

}  // namespace mcdpr::cli
