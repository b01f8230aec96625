// SPDX-License-Identifier: BSD-3-Clause
// The MuJoCo run of a bundled plan (planned once, outside the timing): wall time per run and the
// real-time factor (simulated seconds, the settling included, per wall-clock second).
#include <benchmark/benchmark.h>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/simulation/simulator.h"
#include "mcdpr/solvers/ipopt_solver.h"

namespace mcdpr {
namespace {

void SimulationBenchmark(benchmark::State& state, const char* file) {
  const Scenario s = io::LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/" + file);
  const MotionPlan motion = PlanMotion(TranscriptionPlanner(SolveWithIpopt), s, {});
  sim::SimulationResult r;
  for (auto _ : state) r = sim::Simulate(motion.scenario, motion.samples, motion.commands);
  state.counters["simulated_s"] = r.summary.duration;
  state.counters["real_time_factor"] = r.summary.real_time_factor;
  state.counters["steps_per_s"] =
      (r.summary.duration + sim::SimulationOptions{}.settle_time) / 0.002 / r.summary.wall_time_s;
}

BENCHMARK_CAPTURE(SimulationBenchmark, scenario1, "mopick_scenario1.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(SimulationBenchmark, scenario2, "mopick_scenario2.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace mcdpr
