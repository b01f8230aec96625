// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/report/plan_folder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mcdpr/io/atomic_file.h"
#include "mcdpr/io/motion_csv.h"
#include "mcdpr/io/plan_file.h"
#include "mcdpr/io/replay.h"
#include "mcdpr/io/staged_folder.h"
#include "mcdpr/planning/plan_metrics.h"
#ifdef MCDPR_WITH_PLOTS
#include "mcdpr/plotting/figures.h"
#endif

namespace mcdpr::report {

std::vector<std::string> FigureFiles(const std::vector<std::string>& stems) {
  std::vector<std::string> files;
  for (const std::string& s : stems) {
    files.push_back(s + ".png");
    files.push_back(s + ".svg");
  }
  return files;
}

std::string ReplayScene(const Scenario& scenario, const std::vector<ReplayTrack>& tracks,
                        bool plots) {
  if (!plots || !io::ReplayAvailable()) return {};
  return io::ReplaySceneJson(scenario, tracks);
}

bool PlotsAvailable() {
#ifdef MCDPR_WITH_PLOTS
  return true;
#else
  return false;
#endif
}

io::ReportFigure FigureOf(const std::string& dir, const std::string& stem,
                          const std::string& caption) {
  return {caption, (std::filesystem::path(dir) / (stem + ".png")).string(), stem + ".svg"};
}

namespace {

// A figure needs no more points a curve than this; a faster command rate is drawn at a stride
// (the CSV files keep every sample). At the most samples a motion may have, drawing every one
// took 1.8 s a figure, past the second a Ctrl-C may wait.
constexpr std::size_t kPlotSamples = 4000;

template <class T>
std::vector<T> Thinned(const std::vector<T>& all) {
  if (all.size() <= kPlotSamples) return all;
  const std::size_t stride = (all.size() + kPlotSamples - 1) / kPlotSamples;
  std::vector<T> out;
  for (std::size_t i = 0; i < all.size(); i += stride) out.push_back(all[i]);
  if ((all.size() - 1) % stride != 0) out.push_back(all.back());
  return out;
}

}  // namespace

std::vector<io::ReportFigure> DrawPlanFigures(const std::string& dir, const MotionPlan& motion,
                                              bool plots, const std::function<bool()>& keep_going) {
  if (!plots || !PlotsAvailable() || motion.plan.nodes.size() < 2) return {};
  std::vector<io::ReportFigure> figures;
#ifdef MCDPR_WITH_PLOTS
  const std::filesystem::path d(dir);
  const Scenario& s = motion.scenario;
  // Ctrl-C is seen between the figures (each under a second once thinned);
  // the caller then takes back what was written.
  const std::vector<MotionSample> samples = Thinned(motion.samples);
  const std::vector<CommandSample> commands = Thinned(motion.commands);
  plot::PlotPaths(s, motion.plan, samples, (d / "paths").string());
  figures.push_back(FigureOf(dir, "paths", "Paths of the bases and the platform, top view"));
  if (keep_going && !keep_going()) return figures;
  if (!samples.empty()) {
    plot::PlotVelocities(s, samples, (d / "velocities").string());
    figures.push_back(FigureOf(dir, "velocities", "Velocity profiles of the cubic splines"));
    if (keep_going && !keep_going()) return figures;
  }
  plot::PlotMargin(s, motion.plan, commands, (d / "margin").string());
  figures.push_back(
      FigureOf(dir, "margin", "Capacity margin and cable tensions along the trajectory"));
#endif
  return figures;
}

std::string Number(double v, int decimals) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "n/a");
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

SummaryRows PlanSummaryRows(const MotionPlan& motion, double run_wall_time_s) {
  const Plan& plan = motion.plan;
  const Scenario& s = motion.scenario;
  SummaryRows rows = {{"planner", plan.planner}, {"status", ToString(plan.status)}};
  rows.push_back({"objective (Eq. 13)", Number(plan.objective, 4)});
  if (plan.nodes.size() >= 2 && plan.margins.size() == plan.nodes.size()) {
    const PlanMetrics m = MeasurePlan(plan, s.robot.num_bases());
    rows.push_back({"sum of mu over nodes 2..N (N)", Number(m.sum_margin, 3)});
    if (plan.motion_checked)
      rows.push_back({"min mu over the motion (N)", Number(plan.motion_min_margin, 4)});
    rows.push_back({"min mu at the nodes (N)", Number(m.min_margin, 4)});
    rows.push_back({"platform path (m)", Number(m.platform_length, 3)});
    rows.push_back({"bases' path, total (m)", Number(m.base_total, 3)});
  }
  double max_tension = 0;
  for (const Eigen::VectorXd& t : plan.tensions) {
    if (t.size() > 0) max_tension = std::max(max_tension, t.maxCoeff());
  }
  rows.push_back({"max cable tension at the nodes (N)", Number(max_tension, 3)});
  rows.push_back({"solver iterations", std::to_string(plan.solver.iterations)});
  rows.push_back({"solve time (s)", Number(plan.solver.wall_time_s, 3)});
  if (!plan.solver.linear_solver.empty()) {
    const std::size_t hand_overs = plan.solver.hand_overs.size();
    rows.push_back({"linear solver",
                    plan.solver.linear_solver + (hand_overs ? " (" + std::to_string(hand_overs) +
                                                                  " solves handed over to MUMPS)"
                                                            : "")});
  }
  rows.push_back({"whole run (s)", Number(run_wall_time_s, 3)});
  rows.push_back({"nodes N, dt (s)", std::to_string(s.task.steps) + ", " + Number(s.task.dt, 4)});
  rows.push_back({"repairs, refinements",
                  std::to_string(plan.repairs) + ", " + std::to_string(plan.refinements)});
  if (plan.motion_checked) {
    rows.push_back({"motion between the nodes",
                    plan.motion_violations.empty() ? "feasible" : "violates constraints"});
  }
  return rows;
}

std::vector<std::string> PlanNotes(const MotionPlan& motion) {
  std::vector<std::string> notes;
  for (const Violation& v : motion.plan.violations) notes.push_back("violated: " + v.message);
  for (const Violation& v : motion.plan.motion_violations) {
    notes.push_back("between nodes: " + v.message);
  }
  for (const Violation& v : motion.plan.warnings) notes.push_back("warning: " + v.message);
  return notes;
}

void WriteReport(const std::string& dir, const io::Report& report) {
  io::WriteFileAtomically((std::filesystem::path(dir) / kReportFile).string(),
                          io::ReportHtml(report));
}

std::vector<std::string> PlanFolderFiles() {
  std::vector<std::string> files = {"plan.json", "scenario.yaml", "sim.json", "sim.csv",
                                    "model.xml", "replans.csv",   kReportFile};
  files.insert(files.end(), io::kMotionFiles.begin(), io::kMotionFiles.end());
  for (const auto* stems : {&kPlanFigures, &kSimulationFigures}) {
    for (const std::string& f : FigureFiles(*stems)) files.push_back(f);
  }
  return files;
}

bool WritePlanFiles(const std::string& outdir, const MotionPlan& motion,
                    const std::string& scenario_text, const PlanFolderOptions& options) {
  std::filesystem::create_directories(outdir);
  const std::filesystem::path dir(outdir);
  io::WriteFileAtomically((dir / "scenario.yaml").string(), scenario_text);
  io::WriteMotionFiles(outdir, motion);
  io::Report report;
  report.title = motion.scenario.name + ": plan (" + motion.plan.planner + ")";
  report.status = ToString(motion.plan.status);
  report.good = Planned(motion.plan.status);
  report.summary = PlanSummaryRows(motion, options.wall_time_s);
  report.notes = PlanNotes(motion);
  report.links = {{"plan.json", "plan.json"},
                  {"trajectory.csv", "trajectory.csv"},
                  {"wheels.csv", "wheels.csv"},
                  {"cables.csv", "cables.csv"},
                  {"scenario.yaml", "scenario.yaml"}};
  report.figures = DrawPlanFigures(outdir, motion, options.plots, options.keep_going);
  report.replay_scene = ReplayScene(motion.scenario, {PlannedTrack("plan", motion)}, options.plots);
  WriteReport(outdir, report);
  if (options.keep_going && !options.keep_going()) return false;
  io::WritePlanJson((dir / "plan.json").string(), motion.scenario, motion.plan);
  return true;
}

bool WritePlanFolder(const std::string& outdir, const MotionPlan& motion,
                     const std::string& scenario_text, const PlanFolderOptions& options) {
  // An earlier run's plan goes, and the simulation of the plan it held, which no longer matches.
  return io::WriteWhole(outdir, PlanFolderFiles(), [&](const std::string& staging) {
    // Stopped while plan.json was written, too, the run leaves nothing.
    return WritePlanFiles(staging, motion, scenario_text, options) &&
           !(options.keep_going && !options.keep_going());
  });
}

}  // namespace mcdpr::report
