// The workspace map (issue 7's target: a 200 x 200 grid under 1 s) and the drawing of figures.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "mcdpr/io/scenario_loader.h"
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

}  // namespace
