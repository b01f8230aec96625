// SPDX-License-Identifier: BSD-3-Clause
// The random-task suite (docs/benchmarks.md): plans tasks of model/random_task.h as `mcdpr plan`
// does by default (the drive formulation, its default starts and repairs, the motion checked at
// 100 Hz), optionally validates each plan in MuJoCo, and prints one row per task and a summary:
// the success rate of the tasks the precheck does not refuse, the validation rate of their plans,
// and percentiles of iterations and planning time.
//
//   bench_random_tasks [--first I] [--count N] [--simulate] [--threads T] [--time-limit S]
//                      [--deadline S] [--trace] [--timesteps]
// --time-limit bounds each solve (60 s), --deadline each task's planning (120 s): a task stopped
// there ends `failed`, as `mcdpr plan` stopped by Ctrl-C does. --trace prints a line per NLP
// solve on stderr; --timesteps simulates each plan again at 1/2 and 1/4 of MuJoCo's step and
// counts the plans whose verdict does not change.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/random_task.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"
#ifdef MCDPR_WITH_SIMULATION
#include "mcdpr/simulation/simulator.h"
#endif

namespace {

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(at);
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (at - lo) * (v[hi] - v[lo]);
}

}  // namespace

int main(int argc, char** argv) {
  int first = 0, count = 200, threads = 0;
  double time_limit = 60, deadline = 120;
  bool simulate = false, trace = false, timesteps = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    const auto value = [&] {
      if (a + 1 >= argc) {
        std::fprintf(stderr, "%s: a value is missing\n", arg.c_str());
        std::exit(2);
      }
      return std::string(argv[++a]);
    };
    if (arg == "--first") {
      first = std::stoi(value());
    } else if (arg == "--count") {
      count = std::stoi(value());
    } else if (arg == "--threads") {
      threads = std::stoi(value());
    } else if (arg == "--time-limit") {
      time_limit = std::stod(value());
    } else if (arg == "--deadline") {
      deadline = std::stod(value());
    } else if (arg == "--simulate") {
      simulate = true;
    } else if (arg == "--trace") {
      trace = true;
    } else if (arg == "--timesteps") {
      simulate = timesteps = true;
    } else {
      std::fprintf(stderr, "unknown argument %s\n", arg.c_str());
      return 2;
    }
  }
  const std::string dir = MCDPR_EXAMPLES_DIR;
  const std::vector<mcdpr::Scenario> bundled = {
      mcdpr::io::LoadScenarioFile(dir + "/mopick_scenario1.yaml"),
      mcdpr::io::LoadScenarioFile(dir + "/mopick_scenario2.yaml")};
  // --trace: a line on stderr per NLP solve (its size, iterations, time, linear solver).
  const auto since = std::chrono::steady_clock::now();
  const mcdpr::NlpSolver solver = [trace, since](const mcdpr::nlp::Problem& problem,
                                                 const mcdpr::SolverOptions& o) {
    mcdpr::SolverResult r = mcdpr::SolveWithIpopt(problem, o);
    if (trace) {
      const double at =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
      std::fprintf(stderr,
                   "  %.2f s: solve of %d variables, %d constraints: %d iterations, %.2f s, "
                   "%s%s%s\n",
                   at, problem.num_variables(), problem.num_constraints(), r.iterations,
                   r.wall_time_s, r.message.c_str(),
                   r.hand_over.empty() ? "" : ", MUMPS: ", r.hand_over.c_str());
    }
    return r;
  };
  const mcdpr::TranscriptionPlanner planner(solver);
  std::vector<double> times, iterations;
  int refused = 0, planned = 0, validated = 0, simulated = 0, over30 = 0, over60 = 0;
  int compared = 0, agreed = 0;
  std::printf(
      "task\tname\tbases\tsteps\tstatus\tseconds\titerations\trepairs\tpoints\tmujoco\tblocking\n");
  for (int i = first; i < first + count; ++i) {
    const mcdpr::Scenario task = mcdpr::SuiteTask(bundled, i);
    mcdpr::PlannerOptions options;
    options.threads = threads;
    options.solver.time_limit_s = time_limit;
    const auto begin = std::chrono::steady_clock::now();
    const auto stop = begin + std::chrono::duration<double>(deadline);
    options.keep_going = [stop] { return std::chrono::steady_clock::now() < stop; };
    const mcdpr::MotionPlan motion = mcdpr::PlanMotion(planner, task, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    const mcdpr::Plan& plan = motion.plan;
    // Stopped at the deadline after its solve, a plan has no checked motion: not planned.
    const bool ok =
        mcdpr::Planned(plan.status) && plan.motion_checked && plan.motion_violations.empty();
    std::string mujoco = "-";
    if (plan.refused) {
      ++refused;
    } else {
      times.push_back(seconds);
      iterations.push_back(plan.solver.iterations);
      over30 += seconds > 30;
      over60 += seconds > 60;
    }
    if (ok) {
      ++planned;
#ifdef MCDPR_WITH_SIMULATION
      if (simulate) {
        const mcdpr::sim::SimulationResult r = mcdpr::sim::Simulate(motion);
        const std::vector<std::string> failures = mcdpr::sim::Failures(task, r.summary);
        ++simulated;
        validated += failures.empty();
        mujoco = failures.empty() ? "valid" : failures.front();
        // The verdict again at 1/2 and 1/4 of the integrator's step: it must not change.
        if (timesteps) {
          bool same = true;
          for (const double divisor : {2.0, 4.0}) {
            mcdpr::sim::SimulationOptions finer;
            finer.model.timestep /= divisor;
            const bool valid =
                mcdpr::sim::Failures(task, mcdpr::sim::Simulate(motion, finer).summary).empty();
            if (valid != failures.empty()) {
              same = false;
              mujoco += "; at 1/" + std::to_string(static_cast<int>(divisor)) +
                        " of the step: " + (valid ? "valid" : "fails");
            }
          }
          ++compared;
          agreed += same;
        }
      }
#endif
    }
    std::string blocking = "-";
    if (!ok) {
      const std::vector<mcdpr::Violation>& v =
          plan.violations.empty() ? plan.motion_violations : plan.violations;
      blocking = !plan.motion_checked && mcdpr::Planned(plan.status)
                     ? "stopped at the deadline before its motion was checked"
                 : v.empty() ? plan.solver.message
                             : v.front().message;
      if (!plan.repair_note.empty()) blocking += " (" + plan.repair_note + ")";
    }
    for (const std::string& why : plan.solver.hand_overs) blocking += "; MUMPS: " + why;
    std::printf("%d\t%s\t%d\t%d\t%s\t%.2f\t%d\t%d\t%zu\t%s\t%s\n", i, task.name.c_str(),
                task.robot.num_bases(), task.task.steps, mcdpr::ToString(plan.status).c_str(),
                seconds, plan.solver.iterations, plan.repairs, plan.check_times.size(),
                mujoco.c_str(), blocking.c_str());
    std::fflush(stdout);
  }
  const int attempted = count - refused;
  std::printf("\n# tasks %d, refused by the precheck %d, planned (exit 0) %d of %d (%.1f %%)\n",
              count, refused, planned, attempted, attempted ? 100.0 * planned / attempted : 0.0);
  if (simulated > 0) {
    std::printf("# validated in MuJoCo %d of %d (%.1f %%)\n", validated, simulated,
                100.0 * validated / simulated);
  }
  if (compared > 0) {
    std::printf("# the same verdict at 1, 1/2 and 1/4 of the step: %d of %d\n", agreed, compared);
  }
  std::printf("# seconds: median %.2f, p95 %.2f, max %.2f; over 30 s %d, over 60 s %d\n",
              Percentile(times, 0.5), Percentile(times, 0.95), Percentile(times, 1.0), over30,
              over60);
  std::printf("# iterations of the last solve: median %.0f, p95 %.0f, max %.0f\n",
              Percentile(iterations, 0.5), Percentile(iterations, 0.95),
              Percentile(iterations, 1.0));
  return 0;
}
