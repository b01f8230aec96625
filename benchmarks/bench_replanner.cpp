// SPDX-License-Identifier: BSD-3-Clause
// Replanning latency (orchestration/replanner.h): one warm-started replan of scenario 1, and the
// whole closed loop of the bundled crossing example (examples/crossing_actual.yaml) in MuJoCo with
// the distribution of its replans' wall times and iteration counts as counters.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/orchestration/replanner.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/simulation/closed_loop.h"
#include "mcdpr/solvers/ipopt_solver.h"

namespace mcdpr {
namespace {

Scenario Load(const std::string& file) {
  return io::LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/" + file);
}

const MotionPlan& ScenarioOnePlan() {
  static const MotionPlan plan = PlanMotion(TranscriptionPlanner(SolveWithIpopt),
                                            Load("mopick_scenario1.yaml"), PlannerOptions{});
  return plan;
}

ReplannerOptions NoDeadline() {
  ReplannerOptions o;
  o.deadline_s = 0;
  return o;
}

// The replan at t = 2 s, warm-started from the one at 1.5 s (untimed), the robot on its plan.
void BM_ReplanScenarioOne(benchmark::State& state) {
  const MotionPlan& plan = ScenarioOnePlan();
  int iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Replanner replanner(plan.scenario, plan.plan, SolveWithIpopt, NoDeadline());
    replanner.Replan(1.5, replanner.motion().StateAt(1.5), {});
    const DriveState at = replanner.motion().StateAt(2.0);
    state.ResumeTiming();
    iterations = replanner.Replan(2.0, at, {}).iterations;
  }
  state.counters["ipopt_iterations"] = iterations;
}
BENCHMARK(BM_ReplanScenarioOne)->Unit(benchmark::kMillisecond)->UseRealTime();

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

void BM_ClosedLoopCrossing(benchmark::State& state) {
  const MotionPlan& plan = ScenarioOnePlan();
  const std::vector<MovingObstacle> person =
      Load("crossing_actual.yaml").environment.moving_obstacles;
  sim::ClosedLoopResult r;
  for (auto _ : state) {
    r = sim::SimulateClosedLoop(plan.scenario, plan.plan, person, SolveWithIpopt, NoDeadline(),
                                100);
  }
  std::vector<double> times, iterations;
  int replanned = 0, more_rounds = 0;
  for (const ReplanRecord& x : r.replans) {
    times.push_back(x.solve_time_s * 1e3);
    iterations.push_back(x.iterations);
    replanned += x.outcome == ReplanOutcome::kReplanned;
    more_rounds += x.iterations > NoDeadline().round_iterations;
  }
  state.counters["replans"] = static_cast<double>(r.replans.size());
  state.counters["replanned"] = replanned;
  state.counters["more_rounds"] = more_rounds;
  state.counters["median_ms"] = Quantile(times, 0.5);
  state.counters["p90_ms"] = Quantile(times, 0.9);
  state.counters["worst_ms"] = Quantile(times, 1.0);
  state.counters["median_iterations"] = Quantile(iterations, 0.5);
  state.counters["worst_iterations"] = Quantile(iterations, 1.0);
  state.counters["contacts"] = static_cast<double>(r.simulation.summary.contacts.size());
}
BENCHMARK(BM_ClosedLoopCrossing)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace mcdpr
