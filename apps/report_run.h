// The figures and report.html of each command's output folder (`--no-plots` skips the figures
// and the 3D replay; the page is written either way, with the summary).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "mcdpr/io/report_html.h"
#include "mcdpr/trajectory/motion_planning.h"
#include "mcdpr/trajectory/replay_track.h"

namespace mcdpr::cli {

// Figure stems: a plan folder's, compare's and simulate's (each as STEM.png and STEM.svg).
inline const std::vector<std::string> kPlanFigures = {"paths", "velocities", "margin"};
inline const std::vector<std::string> kCompareFigures = {"comparison"};
inline const std::vector<std::string> kSimulationFigures = {"tracking"};
inline const std::string kReportFile = "report.html";

// STEM.png and STEM.svg of every stem, for io::RemoveEarlierRun.
std::vector<std::string> FigureFiles(const std::vector<std::string>& stems);

void AddNoPlotsFlag(CLI::App& cmd, bool& no_plots);

// False when mcdpr was built without PLplot (MCDPR_BUILD_PLOTS=OFF).
bool PlotsAvailable();

// Draws paths, velocities and margin of the motion into dir (nothing when !plots or without
// PLplot) and returns them as report figures.
std::vector<io::ReportFigure> DrawPlanFigures(const std::string& dir, const MotionPlan& motion,
                                              bool plots);

// The replay's scene of the tracks for report.html ("" when !plots or the build has no replay).
std::string ReplayScene(const Scenario& scenario, const std::vector<ReplayTrack>& tracks,
                        bool plots);

// A report figure for dir/STEM.png drawn by one of mcdpr::plot's functions.
io::ReportFigure FigureOf(const std::string& dir, const std::string& stem,
                          const std::string& caption);

using SummaryRows = std::vector<std::pair<std::string, std::string>>;

// The plan's figures of merit: planner, status, objective, mu, path lengths, solver, N, dt.
SummaryRows PlanSummaryRows(const MotionPlan& motion, double run_wall_time_s);

// Every violation at the nodes and between them, and the warnings, as report notes.
std::vector<std::string> PlanNotes(const MotionPlan& motion);

// "%.*f" of v.
std::string Number(double v, int decimals);

// Writes dir/report.html atomically.
void WriteReport(const std::string& dir, const io::Report& report);

}  // namespace mcdpr::cli
