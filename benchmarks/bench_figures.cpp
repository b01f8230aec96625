// SPDX-License-Identifier: BSD-3-Clause
// The workspace map (issue 7's target: a 200 x 200 grid under 1 s), the drawing of figures and
// the replay of report.html.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "mcdpr/io/replay.h"
#include "mcdpr/io/report_html.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/planning/initial_guess.h"
#include "mcdpr/wrench/workspace_map.h"
#ifdef MCDPR_WITH_PLOTS
#include "mcdpr/plotting/figures.h"
#endif

namespace {

using namespace mcdpr;

const Scenario& ScenarioOne() {
  static const Scenario s =
      io::LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/mopick_scenario1.yaml");
  return s;
}

// 201 x 201 points over 4 m x 4 m of scenario 1's floor, the bases at the start.
WorkspaceGrid MapScenarioOne() {
  const Scenario& s = ScenarioOne();
  return MapWorkspace(WrenchModelOf(s), StartState(s).tail(2 * s.robot.num_bases()),
                      s.task.start.z(), {0.0, 0.5}, {4.0, 4.5}, 0.02);
}

void BM_WorkspaceMap200x200(benchmark::State& state) {
  for (auto _ : state) {
    const WorkspaceGrid g = MapScenarioOne();
    benchmark::DoNotOptimize(g.margin.data());
  }
  state.counters["points"] = static_cast<double>(MapScenarioOne().margin.size());
}
BENCHMARK(BM_WorkspaceMap200x200)->Unit(benchmark::kMillisecond);

#ifdef MCDPR_WITH_PLOTS
void BM_PlotWorkspace200x200(benchmark::State& state) {
  const WorkspaceGrid g = MapScenarioOne();
  const std::string stem =
      (std::filesystem::temp_directory_path() / "mcdpr_bench_workspace").string();
  for (auto _ : state) plot::PlotWorkspace(ScenarioOne(), g, stem);
}
BENCHMARK(BM_PlotWorkspace200x200)->Unit(benchmark::kMillisecond);
#endif

// The replay's part of a plan page of scenario 1 (47 nodes, 34.5 s at 100 Hz: 3451 samples, 864
// frames kept): the planned track, the scene's JSON and the page with three.js inlined.
void BM_ReplayPageScenarioOne(benchmark::State& state) {
  const Scenario& s = ScenarioOne();
  const MotionPlan motion =
      ProfilePlan(s, MakePlan(s, WrenchModelOf(s), StraightFormationGuess(s).nodes), 100.0);
  std::size_t bytes = 0;
  for (auto _ : state) {
    io::Report report;
    report.title = s.name;
    report.replay_scene = io::ReplaySceneJson(s, {PlannedTrack("plan", motion)});
    const std::string page = io::ReportHtml(report);
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["page_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_ReplayPageScenarioOne)->Unit(benchmark::kMillisecond);

}  // namespace
