// SPDX-License-Identifier: BSD-3-Clause
// The output folder of a plan, as `mcdpr plan` and the Python module's Plan.write make it: the
// command files, the scenario, the figures, report.html with its 3D replay and, last, plan.json;
// and the report pieces that `compare` and `simulate` share (figure files, summary rows, notes).
// Library code: no process state (the caller's keep_going is how a Ctrl-C reaches it).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "mcdpr/io/report_html.h"
#include "mcdpr/trajectory/motion_plan.h"
#include "mcdpr/trajectory/replay_track.h"

namespace mcdpr::report {

// Figure stems: a plan folder's, compare's and simulate's (each as STEM.png and STEM.svg).
inline const std::vector<std::string> kPlanFigures = {"paths", "velocities", "margin"};
inline const std::vector<std::string> kCompareFigures = {"comparison"};
inline const std::vector<std::string> kSimulationFigures = {"tracking"};
inline const std::string kReportFile = "report.html";

// STEM.png and STEM.svg of every stem, for io::RemoveEarlierRun.
std::vector<std::string> FigureFiles(const std::vector<std::string>& stems);

// False when mcdpr was built without PLplot (MCDPR_BUILD_PLOTS=OFF).
bool PlotsAvailable();

// Draws paths, velocities and margin of the motion into dir (nothing when !plots or without
// PLplot) and returns them as report figures; stops between figures once keep_going is false.
std::vector<io::ReportFigure> DrawPlanFigures(const std::string& dir, const MotionPlan& motion,
                                              bool plots,
                                              const std::function<bool()>& keep_going = {});

// A report figure for dir/STEM.png drawn by one of mcdpr::plot's functions.
io::ReportFigure FigureOf(const std::string& dir, const std::string& stem,
                          const std::string& caption);

// The replay's scene of the tracks for report.html ("" when !plots or the build has no replay).
std::string ReplayScene(const Scenario& scenario, const std::vector<ReplayTrack>& tracks,
                        bool plots);

using SummaryRows = std::vector<std::pair<std::string, std::string>>;

// The plan's figures of merit: planner, status, objective, mu, path lengths, solver, N, dt.
SummaryRows PlanSummaryRows(const MotionPlan& motion, double run_wall_time_s);

// Every violation at the nodes and between them, and the warnings, as report notes.
std::vector<std::string> PlanNotes(const MotionPlan& motion);

// "%.*f" of v.
std::string Number(double v, int decimals);

// Writes dir/report.html atomically.
void WriteReport(const std::string& dir, const io::Report& report);

struct PlanFolderOptions {
  bool plots = true;                 // the figures and the replay
  double wall_time_s = 0;            // the run's, for the summary
  std::function<bool()> keep_going;  // false: stop and take back what was written
};

// Every file a plan folder may hold, a simulation's included: what a new run removes first.
std::vector<std::string> PlanFolderFiles();

// Writes trajectory.csv, wheels.csv, cables.csv, scenario.yaml (scenario_text, the scenario the
// plan was made from, so that the folder is all `mcdpr simulate` needs), the figures, report.html
// and, last, plan.json into dir (created). Returns false, before plan.json, once keep_going is
// false. For a folder that a caller stages (io::WriteWhole), as `compare` does.
bool WritePlanFiles(const std::string& dir, const MotionPlan& motion,
                    const std::string& scenario_text, const PlanFolderOptions& options = {});

// The plan folder made whole or not at all: the files of WritePlanFiles staged beside dir, then
// moved into dir (created) in place of an earlier run's plan, simulation, figures and page.
// Stopped by keep_going, or failing (a full disk), it leaves dir as it was; false when stopped.
bool WritePlanFolder(const std::string& dir, const MotionPlan& motion,
                     const std::string& scenario_text, const PlanFolderOptions& options = {});

}  // namespace mcdpr::report
