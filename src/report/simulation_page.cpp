// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/report/simulation_page.h"

#include <cmath>
#include <filesystem>

#include "mcdpr/report/plan_folder.h"
#include "mcdpr/simulation/report.h"
#ifdef MCDPR_WITH_PLOTS
#include "mcdpr/plotting/figures.h"
#endif

namespace mcdpr::report {

io::Report SimulationPage(const std::string& dir, const Scenario& task, const io::PlanFile& file,
                          const MotionPlan& motion, const sim::SimulationResult& r,
                          const std::vector<std::string>& failures,
                          const sim::SimulationOptions& options, bool plots,
                          const std::vector<ReplanRecord>* replans,
                          const std::function<bool()>& keep_going) {
  const sim::SimulationSummary& s = r.summary;
  io::Report report;
  report.title = task.name + ": simulated in MuJoCo";
  report.status = failures.empty() ? "the simulation validates the plan" : "failed checks";
  report.good = failures.empty();
  report.summary = {{"planner", file.planner},
                    {"plan status", file.status},
                    {"objective (Eq. 13)", Number(file.objective, 4)},
                    {"solver iterations", std::to_string(file.iterations)},
                    {"solve time (s)", Number(file.solve_time_s, 3)},
                    {"platform error, max (m)", Number(s.max_error, 4)},
                    {"platform error, max at (s)", Number(s.max_error_time, 2)},
                    {"platform error, RMS (m)", Number(s.rms_error, 4)},
                    {"max tension (N)", Number(s.max_tension, 3)},
                    {"max base tilt (rad)", Number(s.max_tilt, 4)},
                    {"contacts", std::to_string(s.contacts.size())},
                    {"bases tipped", std::to_string(s.tipped.size())},
                    {"simulated time (s)", Number(s.duration, 2)},
                    {"real-time factor", Number(s.real_time_factor, 1)}};
  report.notes = failures;
  for (std::size_t b = 0; b < s.start_wheel_friction.size(); ++b) {
    // Why a base tips or slides from the first instant: the statics of docs/simulation.md.
    const double need = s.start_wheel_friction[b];
    const double has = task.robot.bases[b].wheel_friction;
    if (need <= has) continue;
    report.notes.push_back("base " + task.robot.bases[b].name + " at its start heading " +
                           (std::isfinite(need) ? "needs a wheel friction of " + Number(need, 3)
                                                : "tips whatever the wheel friction") +
                           " to hold still with free-rolling casters; its wheel_friction is " +
                           Number(has, 3));
  }
  report.links = {{"sim.json", "sim.json"}, {"sim.csv", "sim.csv"}, {"model.xml", "model.xml"}};
  if (replans) {
    const sim::ReplanSummary rs = sim::Summarize(*replans);
    report.summary.push_back({"replans (replanned / kept / stopping)",
                              std::to_string(rs.count) + " (" + std::to_string(rs.replanned) +
                                  " / " + std::to_string(rs.kept) + " / " +
                                  std::to_string(rs.stopping) + ")"});
    report.summary.push_back({"replan time, median / worst (s)",
                              Number(rs.median_s, 3) + " / " + Number(rs.worst_s, 3)});
    report.links.push_back({"replans.csv", "replans.csv"});
    for (const ReplanRecord& r : *replans) {
      if (r.outcome != ReplanOutcome::kReplanned)
        report.notes.push_back("replan at t = " + Number(r.time, 2) + " s: " + ToString(r.outcome) +
                               " (" + r.reason + ")");
    }
  }
  report.figures = DrawPlanFigures(dir, motion, plots, keep_going);
  // The simulated robot solid, the planned one beside it, faint.
  report.replay_scene =
      ReplayScene(task, {sim::SimulatedTrack(task, r), PlannedTrack("planned", motion)}, plots);
#ifdef MCDPR_WITH_PLOTS
  if (plots) {
    plot::TrackingSeries series;
    series.max_error = sim::kMaxPlatformError;
    series.tension_slack = sim::kTensionSlack;
    series.tilt_threshold = options.tilt_threshold;
    series.lift_threshold = options.lift_threshold;
    const int p = task.robot.num_bases();
    series.tension.resize(p);
    series.tilt.resize(p);
    series.lift.resize(p);
    for (const sim::SimulationSample& x : r.samples) {
      series.t.push_back(x.t);
      series.error.push_back(x.error);
      for (int j = 0; j < p; ++j) {
        series.tension[j].push_back(x.tensions[j]);
        series.tilt[j].push_back(x.bases[j].tilt);
        series.lift[j].push_back(x.bases[j].lift);
      }
    }
    plot::PlotTracking(task, series, (std::filesystem::path(dir) / "tracking").string());
    report.figures.push_back(
        FigureOf(dir, "tracking",
                 "Simulated platform error, cable tensions, base tilt and caster lift (Fig. 6)"));
  }
#else
  (void)plots;
#endif
  return report;
}

}  // namespace mcdpr::report
