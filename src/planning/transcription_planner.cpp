// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/transcription_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

#include "mcdpr/nlp/parallel.h"
#include "mcdpr/planning/drive_transcription.h"
#include "mcdpr/planning/greedy_planner.h"
#include "mcdpr/planning/initial_guess.h"
#include "mcdpr/planning/task_precheck.h"
#include "mcdpr/planning/transcription.h"

namespace mcdpr {
namespace {

constexpr double kKeyPoseTolerance = 1e-4;
constexpr double kDriveRepairPush = 1e-6;

PlanStatus StatusOf(SolverStatus solver, bool constraints_hold) {
  if (constraints_hold)
    return solver == SolverStatus::kSolved ? PlanStatus::kOptimal : PlanStatus::kFeasible;
  switch (solver) {
    case SolverStatus::kSolved:
    case SolverStatus::kAcceptable:
    case SolverStatus::kInfeasible:
      return PlanStatus::kInfeasible;
    default:
      return PlanStatus::kFailed;
  }
}

}  // namespace

std::string ToString(Formulation formulation) {
  return formulation == Formulation::kDrive ? "drive" : "paper";
}

TranscriptionSize MeasureTranscription(const RobotModel& m, Formulation formulation) {
  const Scenario& s = m.scenario;
  const WrenchModel& model = *m.wrench;
  const auto size = [&](int nodes) {
    TranscriptionSpec spec = TaskSpec(s);
    spec.keep_out = m.keep_out;
    spec.num_nodes = nodes;
    spec.platform_fixed.clear();
    const std::unique_ptr<nlp::Problem> nlp = formulation == Formulation::kDrive
                                                  ? BuildDriveTranscription(s, model, spec, nullptr)
                                                  : BuildTranscription(s, model, spec, nullptr);
    return TranscriptionSize{nlp->num_variables(), nlp->num_constraints(), nlp->JacobianNonzeros(),
                             nlp->HessianNonzeros()};
  };
  const TranscriptionSize two = size(2), three = size(3);
  const long long extra = s.task.steps - 2;
  return {two.variables + extra * (three.variables - two.variables),
          two.constraints + extra * (three.constraints - two.constraints),
          two.jacobian_nonzeros + extra * (three.jacobian_nonzeros - two.jacobian_nonzeros),
          two.hessian_nonzeros + extra * (three.hessian_nonzeros - two.hessian_nonzeros)};
}

std::optional<Refusal> TranscriptionRefusal(const RobotModel& m, Formulation formulation) {
  const Scenario& s = m.scenario;
  const int p = s.robot.num_bases();
  if (p > kMaxPlannerBases) {
    return Refusal{
        RefusalReason::kTooManyBases,
        "robot.bases: " + std::to_string(p) + " bases, the direct transcription plans at most " +
            std::to_string(kMaxPlannerBases) + " (the greedy planner walks more, up to N p^2 = " +
            std::to_string(static_cast<long>(kMaxGreedyWork)) + ")"};
  }
  const TranscriptionSize size = MeasureTranscription(m, formulation);
  if (size.jacobian_nonzeros > kMaxJacobianNonzeros) {
    return Refusal{
        RefusalReason::kTooLarge,
        "task.steps: N = " + std::to_string(s.task.steps) + " with " + std::to_string(p) +
            " bases makes an NLP of " + std::to_string(size.variables) + " variables and " +
            std::to_string(size.jacobian_nonzeros) + " Jacobian nonzeros, above the limit of " +
            std::to_string(kMaxJacobianNonzeros) + ": plan with fewer steps"};
  }
  return std::nullopt;
}

Plan TranscriptionPlanner::Solve(const RobotModel& m, const PlannerOptions& options) const {
  const Scenario& s = m.scenario;
  const WrenchModel& model = *m.wrench;

  // What no plan can do needs no solve (task_precheck.h).
  const std::vector<Violation> unreachable = PrecheckTask(m, formulation_);
  if (!unreachable.empty()) {
    Plan plan = MakePlan(s, model, StraightFormationGuess(s).nodes);
    plan.planner = name();
    plan.initial_guess = "straight formation (not solved: the task fails a test before solving)";
    plan.status = PlanStatus::kInfeasible;
    // What blocks the task, and nothing of the unsolved guess: its own violations (a hundred
    // lines for a scenario whose cables cannot lift the platform) would bury the reason.
    plan.violations = unreachable;
    plan.refused = true;
    return plan;
  }
  const int starts = options.warm_start   ? 1
                     : options.starts > 0 ? options.starts
                                          : DefaultStarts(formulation_);
  const int threads = nlp::ThreadsOrCores(options.threads);
  // The threads the starts leave free evaluate each start's NLP.
  const int evaluation_threads = threads / std::max(1, std::min(threads, starts));
  if (starts == 1) return SolveStart(m, options, 0, true, evaluation_threads);

  // Each start writes only its own slot and every solve is deterministic, so the choice below
  // sees the same plans whatever the number of threads and the order they finish in.
  std::vector<Plan> plans(starts);
  std::vector<std::exception_ptr> errors(starts);
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int k = next++; k < starts; k = next++) {
      // Stopped: the starts not begun are not begun (each would build its NLP and key poses).
      if (options.stopped()) {
        plans[k].status = PlanStatus::kFailed;
        plans[k].starts = {{k, "not begun (stopped)", PlanStatus::kFailed, 0, 0, 0}};
        continue;
      }
      try {
        const auto begin = std::chrono::steady_clock::now();
        plans[k] = SolveStart(m, options, k, false, evaluation_threads);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        plans[k].starts = {{k, plans[k].initial_guess, plans[k].status, plans[k].objective,
                            plans[k].solver.iterations, wall}};
        if (options.on_start) options.on_start(plans[k].starts[0]);
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  // Each start's plan does not depend on which thread solves it, nor on how many threads start.
  std::vector<std::thread> pool = nlp::StartThreads(std::min(threads, starts) - 1, work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  int best = 0;
  for (int k = 1; k < starts; ++k) {
    const bool better = Planned(plans[k].status) && (!Planned(plans[best].status) ||
                                                     plans[k].objective < plans[best].objective);
    if (better) best = k;
  }
  std::vector<StartSummary> summaries;
  for (const Plan& p : plans) summaries.push_back(p.starts[0]);
  Plan plan = std::move(plans[best]);
  plan.starts = std::move(summaries);
  return plan;
}

Plan TranscriptionPlanner::SolveStart(const RobotModel& m, const PlannerOptions& options, int start,
                                      bool report_iterations, int evaluation_threads) const {
  const Scenario& s = m.scenario;
  const WrenchModel& model = *m.wrench;
  // Every solve of this start goes through here, so that its plan records each hand-over.
  std::vector<std::string> hand_overs;
  const NlpSolver solver = [this, &hand_overs](const nlp::Problem& p, const SolverOptions& o) {
    SolverResult r = solver_(p, o);
    if (!r.hand_over.empty()) hand_overs.push_back(r.hand_over);
    return r;
  };
  TranscriptionSpec spec = TaskSpec(s);
  spec.keep_out = m.keep_out;
  spec.tightening = options.tightening;
  TranscriptionLayout layout;
  DriveLayout drive_layout;
  const bool drive = formulation_ == Formulation::kDrive;
  const std::unique_ptr<nlp::Problem> problem =
      drive ? BuildDriveTranscription(s, model, spec, &drive_layout)
            : BuildTranscription(s, model, spec, &layout);
  // Its own runner: the starts' solves run at once, each evaluation on its own threads.
  problem->set_block_runner(nlp::ThreadedBlockRunner(evaluation_threads));
  InitialGuess guess;
  if (options.warm_start) {
    guess = {*options.warm_start, "warm start"};
  } else {
    // The key poses only seed the main solve: a looser tolerance is enough for them, and the
    // user's iteration and time limits are meant for the main solve.
    SolverOptions quiet;
    quiet.extra = options.solver.extra;
    quiet.tolerance = kKeyPoseTolerance;
    quiet.on_iteration = [&options](const IterationInfo&) { return !options.stopped(); };
    quiet.keep_going = [&options] { return !options.stopped(); };
    guess = RoutedGuess(m, solver, quiet, VariantOfStart(start));
  }
  if (drive) {
    FillDriveInitialPoint(s, model, drive_layout, guess.nodes, options.warm_start_drive,
                          problem->initial_point());
  } else {
    FillInitialPoint(s, model, layout, guess.nodes, spec.dt, problem->initial_point());
  }

  SolverOptions solve_options = options.solver;
  // The drive NLP's Lagrangian is indefinite almost everywhere (the unicycle rows, the margins):
  // with its exact Hessian IPOPT corrects the inertia at nearly every iteration and factors a
  // denser system. L-BFGS takes fewer iterations at about 60 % of the cost each (scenario 1: 151
  // against 194, 1.7 s against 3.7 s; docs/benchmarks.md). The paper's NLP is the other way round.
  if (!solve_options.hessian)
    solve_options.hessian = drive ? Hessian::kLimitedMemory : Hessian::kExact;
  if (options.warm_start && drive) {
    // A drive repair's NLP is its plan's with check points added at the ends of its sets and
    // blocks: it starts from the plan's whole point (capacities and margins included) and
    // multipliers. Pushed 1e-2 into its bounds it would start 0.25 off its constraints and take
    // as long as the first solve; 1e-6 keeps it within the added points' violation.
    solve_options.warm_multipliers =
        ExtendedTo(options.warm_start_multipliers, *problem, GrowsWithCheckPoints);
    const std::vector<double>& x = solve_options.warm_multipliers.x;
    if (!x.empty()) std::copy(x.begin(), x.end(), problem->initial_point().begin());
    solve_options.warm_start_push = kDriveRepairPush;
    // From a point this close to the repair's optimum, Newton's steps with the exact Hessian
    // converge in 10-30 iterations; L-BFGS starts its curvature pairs afresh and takes 50-210
    // (the random-task suite's tasks 0, 2 and 18: their repairs 2.1-6.0 s against 0.7-1.7 s).
    if (!options.solver.hessian) solve_options.hessian = Hessian::kExact;
  } else if (options.warm_start) {
    // The paper's repairs keep its NLP's sizes: its nodes' initial point, the plan's multipliers.
    solve_options.warm_multipliers = options.warm_start_multipliers;
  }
  solve_options.on_iteration = [&options, report_iterations](const IterationInfo& it) {
    const bool go_on = !report_iterations || !options.on_iteration || options.on_iteration(it);
    return go_on && !options.stopped();
  };
  solve_options.keep_going = [&options] { return !options.stopped(); };
  const SolverResult result = solver(*problem, solve_options);

  std::vector<Eigen::VectorXd> nodes = guess.nodes;
  if (!result.x.empty())
    nodes = drive ? DriveNodesOf(drive_layout, result.x.data())
                  : NodesOf(layout, result.x.data(), spec.start);
  Plan plan = MakePlan(s, model, nodes);
  if (drive && !result.x.empty()) plan.drive = DriveRatesOf(drive_layout, result.x.data());
  plan.multipliers = result.multipliers;
  plan.multipliers.x = result.x;
  plan.planner = name();
  plan.initial_guess = guess.method;
  plan.solver = {result.solver,  result.iterations,    result.wall_time_s,
                 result.message, result.linear_solver, hand_overs};
  plan.status = StatusOf(result.status, plan.violations.empty());
  if (!drive && !Planned(plan.status) && !Converged(result.status)) {
    // Stopped early (a limit, an interruption, a failure) on an iterate that breaks a constraint:
    // the initial guess is the best feasible point known when it meets every constraint. (Not for
    // differential-drive bases: node positions alone are no motion they can drive.)
    Plan fallback = MakePlan(s, model, guess.nodes);
    if (fallback.violations.empty()) {
      fallback.planner = name();
      fallback.initial_guess = guess.method;
      fallback.solver = plan.solver;
      fallback.solver.message +=
          "; its last iterate broke a constraint: the feasible initial guess";
      fallback.status = PlanStatus::kFeasible;
      return fallback;
    }
  }
  return plan;
}

std::optional<Refusal> TranscriptionPlanner::RefusalOf(const RobotModel& model) const {
  return TranscriptionRefusal(model, formulation_);
}

}  // namespace mcdpr
