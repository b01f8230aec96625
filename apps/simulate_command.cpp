// SPDX-License-Identifier: BSD-3-Clause
// mcdpr simulate: runs a planned trajectory in MuJoCo and checks it against the physics.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "flag_checks.h"
#include "interrupt.h"
#include "mcdpr/io/atomic_file.h"
#include "mcdpr/io/plan_file.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/io/staged_folder.h"
#include "mcdpr/model/resample.h"
#include "mcdpr/model/validation.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/report/simulation_page.h"
#include "mcdpr/simulation/closed_loop.h"
#include "mcdpr/simulation/report.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "output_folder.h"
#include "report_run.h"

namespace mcdpr::cli {
namespace {

struct SimulateOptions {
  std::string plandir;
  std::string outdir;
  std::string scenario;
  double rate = kDefaultSampleRate;
  sim::SimulationOptions sim;
  bool quiet = false;
  bool no_plots = false;
  bool replan = false;
  ReplannerOptions replanner;
  std::string actual;  // a scenario file whose moving obstacles move as they really do
};

int RunSimulate(const SimulateOptions& o) {
  const std::filesystem::path plandir(o.plandir);
  const std::string scenario_file =
      o.scenario.empty() ? (plandir / "scenario.yaml").string() : o.scenario;
  Scenario task = io::LoadScenarioFile(scenario_file);
  const io::PlanFile file = io::ReadPlanFile((plandir / "plan.json").string(),
                                             task.robot.num_bases(), [] { return !Interrupted(); });
  if (file.nodes.size() < 2) {
    throw io::ScenarioError((plandir / "plan.json").string() + ": nodes: fewer than two");
  }
  // The plan's own grid (a refined plan has more nodes than its scenario), with the waypoints at
  // their times as the planner put them; one past the plan's last node is not part of the motion.
  io::CheckPlanIsOf(file, (plandir / "plan.json").string(), task, scenario_file);
  CheckSampleCount((file.nodes.size() - 1) * file.dt, o.rate,
                   (plandir / "plan.json").string() + ": nodes and dt");
  task = Resampled(task, static_cast<int>(file.nodes.size()), file.dt);
  std::erase_if(task.task.waypoints,
                [&task](const Waypoint& w) { return w.step > task.task.steps; });
  if (o.outdir.empty()) {
    CheckOutputFolder(o.plandir, "PLANDIR");
  } else {
    CheckOutputFolder(o.outdir, "-o");
  }
  const RobotModel model = MakeRobotModel(task);
  Plan plan = MakePlan(task, *model.wrench, file.nodes);
  plan.drive = file.drive;
  const MotionPlan motion =
      ProfilePlan(model, std::move(plan), o.rate, [] { return !Interrupted(); });
  if (Interrupted()) {
    std::cerr << "interrupted: nothing written\n";
    return kExitInterrupted;
  }
  sim::SimulationOptions options = o.sim;
  options.keep_going = [] { return !Interrupted(); };
  // The obstacles as they really move: the scenario's prediction unless --actual-obstacles says
  // otherwise.
  std::vector<MovingObstacle> actual = task.environment.moving_obstacles;
  if (!o.actual.empty()) actual = io::LoadScenarioFile(o.actual).environment.moving_obstacles;
  Scenario world = task;
  world.environment.moving_obstacles = actual;
  sim::SimulationResult r;
  std::optional<sim::ClosedLoopResult> loop;
  if (o.replan) {
    if (file.drive.empty()) {
      throw UsageError("--replan: " + (plandir / "plan.json").string() +
                       " is no differential-drive plan (it has no wheel rates): plan it with "
                       "--formulation drive");
    }
    // The flags' own ranges are checked by CLI11; what ties two of them is named here.
    const ReplannerOptions& rp = o.replanner;
    if (rp.horizon_s < rp.period_s) {
      throw UsageError("--horizon " + Number(rp.horizon_s, 3) + ": must be at least --period " +
                       Number(rp.period_s, 3) + " (each replan covers the next period)");
    }
    if (rp.round_iterations > rp.max_iterations) {
      throw UsageError("--round-iterations " + std::to_string(rp.round_iterations) +
                       ": must be at most the replan's iteration limit " +
                       std::to_string(rp.max_iterations));
    }
    if (const ValidationIssues bad = sim::ValidateClosedLoop(o.replanner, o.rate); !bad.empty())
      throw UsageError("--period " + Number(rp.period_s, 3) + " with --rate " + Number(o.rate, 3) +
                       ": " + FirstIssue(bad));
    ReplannerOptions replanner = o.replanner;
    replanner.keep_going = [] { return !Interrupted(); };
    loop = sim::SimulateClosedLoop(task, motion.plan, actual, SolveWithIpopt, replanner, o.rate,
                                   options);
    r = loop->simulation;
  } else {
    options.base_motion = motion.base_motion;
    r = sim::Simulate(world, motion.samples, motion.commands, options);
  }
  if (r.summary.interrupted) {
    std::cerr << "interrupted: nothing written\n";
    return kExitInterrupted;
  }
  std::vector<std::string> earlier = FigureFiles(kSimulationFigures);
  for (const std::string& f : FigureFiles(kPlanFigures)) earlier.push_back(f);
  earlier.insert(earlier.begin(), {"sim.json", "sim.csv", "model.xml", "replans.csv", kReportFile});
  const std::vector<std::string> failures =
      loop ? sim::Failures(world, *loop) : sim::Failures(world, r.summary);
  const std::string target = o.outdir.empty() ? o.plandir : o.outdir;
  const WritingPhase writing;
  const bool complete = io::WriteWhole(target, earlier, [&](const std::string& staging) {
    const std::filesystem::path dir(staging);
    io::WriteFileAtomically((dir / "model.xml").string(), r.mjcf);
    io::WriteFileAtomically((dir / "sim.csv").string(), sim::SimulationCsv(task, r));
    if (loop)
      io::WriteFileAtomically((dir / "replans.csv").string(), sim::ReplansCsv(loop->replans));
    // The figures and the replay show the motion as executed (revised by the replans) and the
    // obstacles as they really moved.
    MotionPlan executed = motion;
    executed.scenario.environment.moving_obstacles = actual;
    if (loop) {
      executed.samples = loop->samples;
      executed.commands = loop->commands;
    }
    WriteReport(staging, report::SimulationPage(
                             staging, world, file, executed, r, failures, options, !o.no_plots,
                             loop ? &loop->replans : nullptr, [] { return !Interrupted(); }));
    io::WriteFileAtomically((dir / "sim.json").string(),
                            sim::SummaryJson(world, r.summary, options, failures,
                                             loop ? &*loop : nullptr, o.replanner));
    return !Interrupted();
  });
  if (!complete) {
    std::cerr << "interrupted: nothing written\n";
    return kExitInterrupted;
  }
  const sim::SimulationSummary& s = r.summary;
  std::printf(
      "%s: platform error max %.4f m (t = %.2f s), rms %.4f m; max tension %.3f N; max tilt "
      "%.4f rad; %zu contacts; %zu bases tipped; %.1f s simulated, %.1fx real time\n",
      task.name.c_str(), s.max_error, s.max_error_time, s.rms_error, s.max_tension, s.max_tilt,
      s.contacts.size(), s.tipped.size(), s.duration, s.real_time_factor);
  for (const std::string& f : failures) std::cerr << "failed: " << f << "\n";
  if (!o.quiet && failures.empty()) std::cerr << "the simulation validates the plan\n";
  return failures.empty() ? kExitOk : kExitNotPlanned;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Run a plan folder's trajectory in MuJoCo (sim.csv, sim.json, model.xml)");
  cmd->add_option("plandir", o->plandir, "Folder written by mcdpr plan (plan.json, scenario.yaml)")
      ->required();
  cmd->add_option("-o,--output", o->outdir, "Output folder (default: the plan folder)");
  cmd->add_option("--scenario", o->scenario, "Scenario file (default: PLANDIR/scenario.yaml)");
  cmd->add_option("--rate", o->rate, "Command rate of the controllers, Hz")
      ->check(kFiniteNumber)
      ->check(InRange(10.0, 1000.0));
  cmd->add_option("--timestep", o->sim.model.timestep, "Physics step, s")
      ->check(kFiniteNumber)
      ->check(InRange(1e-4, 0.01));
  cmd->add_option("--settle", o->sim.settle_time, "Time held at the start before t = 0, s")
      ->check(kFiniteNumber)
      ->check(InRange(0.0, 10.0));
  cmd->add_flag("--replan", o->replan,
                "Closed loop: replan the next --horizon every --period from the simulated state "
                "(a drive plan; replans.csv)");
  cmd->add_option("--period", o->replanner.period_s, "Time between replans, s (default 0.5)")
      ->check(kFiniteNumber)
      ->check(InRange(0.05, 10.0));
  cmd->add_option("--horizon", o->replanner.horizon_s, "Replanning horizon, s (default 3)")
      ->check(kFiniteNumber)
      ->check(InRange(0.1, 20.0));
  cmd->add_option("--deadline", o->replanner.deadline_s,
                  "Wall-clock budget of a replan, s (default 0.4; 0: none, deterministic)")
      ->check(kFiniteNumber)
      ->check(InRange(0.0, 10.0));
  cmd->add_option("--round-iterations", o->replanner.round_iterations,
                  "IPOPT iterations between the checks of a replan's iterate: it is taken as soon "
                  "as it passes them, else the solve goes on (default 4)")
      ->check(kWholeNumber)
      ->check(InRange(1, 100));
  cmd->add_option("--threads", o->replanner.threads,
                  "Threads a replan evaluates its NLP on (default: the cores available); the "
                  "replans do not depend on it")
      ->check(kWholeNumber)
      ->check(InRange(1, 1024));
  cmd->add_option("--actual-obstacles", o->actual,
                  "Scenario file whose moving obstacles move as they really do (default: as "
                  "the plan's scenario predicts)");
  cmd->add_flag("-q,--quiet", o->quiet, "No verdict line on stderr when the run passes");
  AddNoPlotsFlag(*cmd, o->no_plots);
  cmd->callback([o, &run] { run = [o] { return RunSimulate(*o); }; });
}

}  // namespace mcdpr::cli
