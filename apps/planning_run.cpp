// SPDX-License-Identifier: BSD-3-Clause
#include "planning_run.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <mutex>

#include "commands.h"
#include "flag_checks.h"
#include "interrupt.h"
#include "mcdpr/io/atomic_file.h"
#include "mcdpr/io/file_error.h"
#include "mcdpr/io/motion_csv.h"
#include "mcdpr/io/plan_file.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/resample.h"
#include "mcdpr/model/validation.h"
#include "mcdpr/planning/greedy_planner.h"
#include "mcdpr/planning/plan_metrics.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "report_run.h"

namespace mcdpr::cli {

void AddPlanningOptions(CLI::App& cmd, PlanningOptions& o) {
  cmd.add_option("--steps", o.steps, "Number of nodes N (waypoints kept at their times)")
      ->check(kWholeNumber)
      ->check(InRange(2, kMaxSteps));
  cmd.add_option("--dt", o.dt, "Euler step, s (default: keep the task's duration)")
      ->check(kFiniteNumber)
      ->check(InRange(kMinStep, kMaxDuration));
  cmd.add_option("--tipping-heading", o.tipping_heading,
                 "Tipping conditions for the bases parallel to F0 (fixed) or for every heading "
                 "(worst_case, what a differential drive needs); default: the scenario's")
      ->check(CLI::IsMember({"fixed", "worst_case"}));
  cmd.add_option("--formulation", o.formulation,
                 "drive: differential-drive bases and the motion between the nodes in the NLP "
                 "(default); paper: the paper's Eqs. 9-19, bases as points, constraints at the "
                 "nodes, spline and repairs afterwards")
      ->check(CLI::IsMember({"drive", "paper"}));
  cmd.add_option("--k1", o.k1, "Weight of the capacity margin term")
      ->check(kFiniteNumber)
      ->check(kNonNegative);
  cmd.add_option("--k2", o.k2, "Weight of the base motion term")
      ->check(kFiniteNumber)
      ->check(kNonNegative);
  cmd.add_option("--tol", o.tolerance, "IPOPT tolerance")->check(kFiniteNumber)->check(kPositive);
  cmd.add_option("--max-iter", o.max_iterations, "IPOPT iteration limit")
      ->check(kWholeNumber)
      ->check(InRange(0, RequestLimits::kMaxIterations));
  cmd.add_option("--time-limit", o.time_limit, "Wall-clock limit of the solve, s")
      ->check(kFiniteNumber)
      ->check(kNonNegative);
  cmd.add_option(
         "--hessian", o.hessian,
         "Exact Hessian or IPOPT's L-BFGS approximation (default: limited-memory for the drive "
         "formulation, exact for the paper's and the key poses)")
      ->check(CLI::IsMember({"exact", "limited-memory"}));
  cmd.add_option("--ipopt-option", o.ipopt_options, "Any IPOPT option as NAME=VALUE (repeatable)");
  cmd.add_option("--rate", o.rate, "Sampling rate of the command files, Hz")
      ->check(kFiniteNumber)
      ->check(InRange(RequestLimits::kMinRate, RequestLimits::kMaxRate));
  cmd.add_option("--refinements", o.refinements,
                 "Times N may be doubled to make the motion feasible between the nodes")
      ->check(kWholeNumber)
      ->check(InRange(0, RequestLimits::kMaxRefinements));
  cmd.add_option("--repairs", o.repairs,
                 "Times the nodes may be planned again with bounds tightened where the motion "
                 "breaks them between the nodes (0: plan the nodes once, no end ramp)")
      ->check(kWholeNumber)
      ->check(InRange(0, RequestLimits::kMaxRepairs));
  cmd.add_option("--starts", o.starts,
                 "Initial guesses the transcription solves from (formations and sides of the "
                 "routes), keeping the best plan (default: 1 for the drive formulation, 3 for "
                 "the paper's)")
      ->check(kWholeNumber)
      ->check(InRange(1, RequestLimits::kMaxStarts));
  cmd.add_option("--threads", o.threads,
                 "Threads the starts run on, those they leave free evaluating each start's NLP "
                 "(default: the cores available); the plan does not depend on it")
      ->check(kWholeNumber)
      ->check(InRange(1, RequestLimits::kMaxThreads));
  cmd.add_flag("-q,--quiet", o.quiet, "No progress lines on stderr");
  cmd.add_flag("-v,--verbose", o.verbose, "IPOPT's own iteration output");
  AddNoPlotsFlag(cmd, o.no_plots);
}

Scenario LoadTask(const std::string& path, const PlanningOptions& o) {
  Scenario s = io::LoadScenarioFile(path);
  if (o.steps > 0 || o.dt > 0) s = Resampled(s, o.steps > 0 ? o.steps : s.task.steps, o.dt);
  if (o.k1 >= 0) s.planner.weight_capacity_margin = o.k1;
  if (o.k2 >= 0) s.planner.weight_base_motion = o.k2;
  if (!o.tipping_heading.empty()) {
    s.robot.tipping_heading =
        o.tipping_heading == "worst_case" ? TippingHeading::kWorstCase : TippingHeading::kFixed;
  }
  const std::vector<ValidationIssue> issues = ValidateScenario(s);
  if (!issues.empty()) {
    throw io::ScenarioError(path + ": with the command-line overrides: " + issues[0].path + ": " +
                            issues[0].message);
  }
  CheckSampleCount((s.task.steps - 1) * s.task.dt, o.rate, path + ": task.dt and task.steps");
  return s;
}

PlanningRequest MakeRequest(const PlanningOptions& o, PlannerKind planner,
                            std::optional<Formulation> formulation) {
  PlanningRequest request;
  request.planner = planner;
  request.formulation = formulation.value_or(FormulationOf(o.formulation).value());
  request.sample_rate = o.rate;
  request.max_refinements = o.refinements;
  request.max_repairs = o.repairs;
  SolverOptions& solver = request.options.solver;
  solver.tolerance = o.tolerance;
  solver.max_iterations = o.max_iterations;
  solver.time_limit_s = o.time_limit;
  solver.print_level = o.verbose ? 5 : 0;
  if (!o.hessian.empty()) {
    solver.hessian = o.hessian == "exact" ? Hessian::kExact : Hessian::kLimitedMemory;
  }
  for (const std::string& kv : o.ipopt_options) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError("--ipopt-option: expected NAME=VALUE, got '" + kv + "'");
    }
    solver.extra.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  request.options.starts = o.starts;
  request.options.threads = o.threads;
  // The flags' own ranges are CLI11's checks, from the same limits; what is left is named here.
  const std::vector<std::pair<std::string, std::string>> flags = {
      {"starts", "--starts"},
      {"threads", "--threads"},
      {"sample_rate", "--rate"},
      {"max_repairs", "--repairs"},
      {"max_refinements", "--refinements"},
      {"solver.tolerance", "--tol"},
      {"solver.max_iterations", "--max-iter"},
      {"solver.time_limit_s", "--time-limit"}};
  if (const ValidationIssues bad = request.Validate(); !bad.empty()) {
    std::string flag = "command line";
    for (const auto& [path, name] : flags) flag = path == bad[0].path ? name : flag;
    throw UsageError(flag + ": " + bad[0].message);
  }
  if (const ValidationIssues bad = ValidateIpoptOptions(solver); !bad.empty()) {
    throw UsageError(bad[0].path == "ipopt_option" ? "--ipopt-option: " + bad[0].message
                                                   : "command line: " + FirstIssue(bad));
  }
  return request;
}

PlanningRun RunPlanning(const Planner& planner, PlanningRequest request, const RobotModel& task,
                        const PlanningOptions& o, const std::string& label) {
  const std::string prefix = label.empty() ? "" : label + ": ";
  PlannerOptions& options = request.options;
  options.on_iteration = [&](const IterationInfo& it) {
    if (!o.quiet) {
      std::fprintf(stderr, "%siter %4d  objective %12.6f  violation %9.3e  %.3f s\n",
                   prefix.c_str(), it.iteration, it.objective, it.primal_infeasibility,
                   it.elapsed_s);
    }
    return !Interrupted();
  };
  options.keep_going = [] { return !Interrupted(); };
  std::mutex print;
  options.on_start = [&](const StartSummary& start) {
    if (o.quiet) return;
    const std::lock_guard lock(print);
    std::fprintf(stderr, "%sstart %d (%s): %s, objective %.6f, %d iterations, %.3f s\n",
                 prefix.c_str(), start.index + 1, start.initial_guess.c_str(),
                 ToString(start.status).c_str(), start.objective, start.iterations,
                 start.wall_time_s);
  };
  const auto begin = std::chrono::steady_clock::now();
  PlanningRun run{PlanMotion(planner, request, task), 0, false};
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  run.interrupted = Interrupted();
  return run;
}

bool WritePlanFolder(const std::string& outdir, const PlanningRun& run,
                     const std::string& scenario_file, bool plots) {
  const WritingPhase writing;
  return report::WritePlanFolder(outdir, run.motion, io::ReadScenarioFile(scenario_file),
                                 {plots, run.wall_time_s, [] { return !Interrupted(); }});
}

void PrintPlanSummary(const MotionPlan& motion, const std::string& label) {
  const Plan& plan = motion.plan;
  const double min_mu = plan.nodes.size() >= 2 && plan.margins.size() == plan.nodes.size()
                            ? MeasurePlan(plan, motion.scenario.robot.num_bases()).min_margin
                            : std::numeric_limits<double>::quiet_NaN();
  const std::string name =
      label.empty() ? motion.scenario.name : motion.scenario.name + " " + label;
  // The margin the robot holds is the motion's; the nodes' (the paper's figure) beside it.
  char margin[96];
  if (plan.motion_checked) {
    std::snprintf(margin, sizeof margin, "min mu %.4f N (nodes %.4f N)", plan.motion_min_margin,
                  min_mu);
  } else {
    std::snprintf(margin, sizeof margin, "min mu %.4f N at the nodes", min_mu);
  }
  std::printf("%s: %s, objective %.6f, %s, %d iterations, %.3f s solve, N = %d, %d repairs%s\n",
              name.c_str(), ToString(plan.status).c_str(), plan.objective, margin,
              plan.solver.iterations, plan.solver.wall_time_s, motion.scenario.task.steps,
              plan.repairs, plan.refinements ? " (refined)" : "");
  const std::string prefix = label.empty() ? "" : label + ": ";
  for (const Violation& v : plan.violations)
    std::cerr << prefix << "violated: " << v.message << "\n";
  if (plan.refused) {
    std::cerr << prefix << "no solve ran: the task fails the test above before any planning\n";
    return;
  }
  for (const Violation& v : plan.motion_violations) {
    std::cerr << prefix << "between nodes: " << v.message << "\n";
  }
  if (!plan.repair_note.empty())
    std::cerr << prefix << "repairs stopped: " << plan.repair_note << "\n";
  for (const Violation& v : plan.warnings) std::cerr << prefix << "warning: " << v.message << "\n";
  for (const std::string& why : plan.solver.hand_overs)
    std::cerr << prefix << "note: a solve left LDL for MUMPS: " << why << "\n";
}

}  // namespace mcdpr::cli
