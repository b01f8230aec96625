// Cost of evaluating each block of the transcription NLP of scenario 1 at its initial guess.
#include <benchmark/benchmark.h>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/planning/initial_guess.h"
#include "mcdpr/planning/transcription.h"

namespace mcdpr {
namespace {

struct Fixture {
  Scenario scenario = io::LoadScenarioFile(MCDPR_EXAMPLES_DIR "/mopick_scenario1.yaml");
  WrenchModel model{scenario.robot,
                    MakeRequiredWrenchSet(scenario.robot.platform_mass, scenario.robot.gravity,
                                          scenario.task.disturbance)};
  TranscriptionLayout layout;
  std::unique_ptr<nlp::Problem> problem =
      BuildTranscription(scenario, model, TaskSpec(scenario), &layout);
  Fixture() {
    FillInitialPoint(scenario, model, layout, StraightFormationGuess(scenario).nodes,
                     scenario.task.dt, problem->initial_point());
  }
};

Fixture& Get() {
  static Fixture f;
  return f;
}

void BM_Block(benchmark::State& state) {
  Fixture& f = Get();
  const nlp::Component& c = *f.problem->constraints()[state.range(0)];
  const int what = static_cast<int>(state.range(1));
  std::vector<double> out(std::max({c.rows(), c.JacobianNonzeros(), c.HessianNonzeros()}));
  std::vector<double> weights(c.rows(), 1.0);
  const std::span<const double> x = f.problem->initial_point();
  const std::span<double> all(out);
  for (auto _ : state) {
    if (what == 0) c.Values(x, all.first(c.rows()));
    if (what == 1) c.JacobianValues(x, all.first(c.JacobianNonzeros()));
    if (what == 2) c.HessianValues(x, weights, all.first(c.HessianNonzeros()));
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(c.name() + (what == 0 ? " values" : what == 1 ? " jacobian" : " hessian"));
}
BENCHMARK(BM_Block)->ArgsProduct({{0, 1, 2, 3, 4, 5}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mcdpr
