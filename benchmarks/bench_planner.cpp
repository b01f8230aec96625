// SPDX-License-Identifier: BSD-3-Clause
// Whole plans: scenario 1, scenario 2, and scenario 1 on finer grids (N-1 times 2, 4, 8, dt
// divided alike, waypoints at the same times), by the direct transcription of both formulations
// (drive: differential-drive bases and the motion between the nodes, with L-BFGS in IPOPT's
// extended KKT system, with IPOPT's default Sherman-Morrison L-BFGS and with the exact Hessian;
// paper: Eqs. 9-19) and by
// the greedy baseline. Reports wall time, solver iterations (greedy: coordinate sweeps),
// objective.
#include <benchmark/benchmark.h>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/resample.h"
#include "mcdpr/planning/greedy_planner.h"
#include "mcdpr/planning/initial_guess.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"

namespace mcdpr {
namespace {

void Run(benchmark::State& state, const Planner& planner, const char* file, int refine,
         const PlannerOptions& options = {}) {
  Scenario s = io::LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/" + file);
  if (refine > 1) s = Resampled(s, (s.task.steps - 1) * refine + 1, s.task.dt / refine);
  Plan plan;
  for (auto _ : state) plan = planner.Solve(s, options);
  state.counters["N"] = s.task.steps;
  state.counters["iterations"] = plan.solver.iterations;
  state.counters["solver_s"] = plan.solver.wall_time_s;
  state.counters["objective"] = plan.objective;
  state.counters["planned"] = Planned(plan.status);
}

// On the cores available, as `mcdpr plan` (one start: its NLP's blocks evaluated on them all).
PlannerOptions OnTheCores() {
  PlannerOptions options;
  options.threads = 0;
  return options;
}

// threads 1: what the evaluations on the other cores save.
void DriveBenchmark(benchmark::State& state, const char* file, int refine, int threads = 0) {
  PlannerOptions options;
  options.threads = threads;
  Run(state, TranscriptionPlanner(SolveWithIpopt, Formulation::kDrive), file, refine, options);
}

// L-BFGS's update through IPOPT's default Sherman-Morrison back solves instead of as rows of the
// KKT system (mcdpr's choice with LDL).
void DriveShermanMorrisonBenchmark(benchmark::State& state, const char* file, int refine) {
  PlannerOptions options = OnTheCores();
  options.solver.extra = {{"limited_memory_aug_solver", "sherman-morrison"}};
  Run(state, TranscriptionPlanner(SolveWithIpopt, Formulation::kDrive), file, refine, options);
}

// The drive formulation with its exact Hessian instead of the default L-BFGS.
void DriveExactBenchmark(benchmark::State& state, const char* file, int refine) {
  PlannerOptions options = OnTheCores();
  options.solver.hessian = Hessian::kExact;
  Run(state, TranscriptionPlanner(SolveWithIpopt, Formulation::kDrive), file, refine, options);
}

// One start (the routed guess), as the paper's own transcription.
void PaperBenchmark(benchmark::State& state, const char* file, int refine) {
  PlannerOptions options = OnTheCores();
  options.starts = 1;
  Run(state, TranscriptionPlanner(SolveWithIpopt, Formulation::kPaper), file, refine, options);
}

// The paper's formulation from several starts (its default, 3) on 1 or 2 threads.
void PaperStartsBenchmark(benchmark::State& state, const char* file, int starts, int threads) {
  PlannerOptions options;
  options.starts = starts;
  options.threads = threads;
  Run(state, TranscriptionPlanner(SolveWithIpopt, Formulation::kPaper), file, 1, options);
}

void GreedyBenchmark(benchmark::State& state, const char* file) {
  Run(state, GreedyPlanner(), file, 1);
}

BENCHMARK_CAPTURE(DriveBenchmark, scenario1, "mopick_scenario1.yaml", 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(DriveBenchmark, scenario2, "mopick_scenario2.yaml", 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(DriveBenchmark, scenario1_1thread, "mopick_scenario1.yaml", 1, 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(DriveBenchmark, scenario1_Nx4, "mopick_scenario1.yaml", 4)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(DriveShermanMorrisonBenchmark, scenario1, "mopick_scenario1.yaml", 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(DriveShermanMorrisonBenchmark, scenario2, "mopick_scenario2.yaml", 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(DriveShermanMorrisonBenchmark, scenario1_Nx4, "mopick_scenario1.yaml", 4)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(DriveExactBenchmark, scenario1, "mopick_scenario1.yaml", 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(PaperBenchmark, scenario1, "mopick_scenario1.yaml", 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(PaperBenchmark, scenario2, "mopick_scenario2.yaml", 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(PaperStartsBenchmark, scenario1_3starts_1thread, "mopick_scenario1.yaml", 3, 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(PaperStartsBenchmark, scenario1_3starts_2threads, "mopick_scenario1.yaml", 3, 2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(PaperStartsBenchmark, scenario2_3starts_2threads, "mopick_scenario2.yaml", 3, 2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(GreedyBenchmark, scenario1, "mopick_scenario1.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(GreedyBenchmark, scenario2, "mopick_scenario2.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(PaperBenchmark, scenario1_Nx2, "mopick_scenario1.yaml", 2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(PaperBenchmark, scenario1_Nx4, "mopick_scenario1.yaml", 4)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(PaperBenchmark, scenario1_Nx8, "mopick_scenario1.yaml", 8)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace mcdpr

namespace mcdpr {
namespace {

// The routed initial guess alone (key-pose solves and grid routes) of scenario 1.
void BM_RoutedGuess(benchmark::State& state) {
  const Scenario s = io::LoadScenarioFile(MCDPR_EXAMPLES_DIR "/mopick_scenario1.yaml");
  SolverOptions options;
  options.tolerance = 1e-4;
  const RobotModel robot = MakeRobotModel(s);
  for (auto _ : state) benchmark::DoNotOptimize(RoutedGuess(robot, SolveWithIpopt, options));
}
BENCHMARK(BM_RoutedGuess)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mcdpr
