// SPDX-License-Identifier: BSD-3-Clause
// Cost of evaluating each block of the transcription NLPs of scenario 1 (the paper's and the
// differential-drive one) at their initial guesses: values, Jacobian and Hessian of each.
#include <benchmark/benchmark.h>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/planning/drive_transcription.h"
#include "mcdpr/planning/initial_guess.h"
#include "mcdpr/planning/transcription.h"

namespace mcdpr {
namespace {

enum Formulation { kPaper = 0, kDrive = 1 };

struct Fixture {
  Scenario scenario = io::LoadScenarioFile(MCDPR_EXAMPLES_DIR "/mopick_scenario1.yaml");
  WrenchModel model{scenario.robot,
                    MakeRequiredWrenchSet(scenario.robot.platform_mass, scenario.robot.gravity,
                                          scenario.task.disturbance)};
  std::unique_ptr<nlp::Problem> problem;
  std::vector<const nlp::Component*> blocks;  // constraints, then costs
  explicit Fixture(Formulation f) {
    const std::vector<Eigen::VectorXd> guess = StraightFormationGuess(scenario).nodes;
    if (f == kPaper) {
      TranscriptionLayout layout;
      problem = BuildTranscription(scenario, model, TaskSpec(scenario), &layout);
      FillInitialPoint(scenario, model, layout, guess, scenario.task.dt, problem->initial_point());
    } else {
      DriveLayout layout;
      problem = BuildDriveTranscription(scenario, model, TaskSpec(scenario), &layout);
      FillDriveInitialPoint(scenario, model, layout, guess, {}, problem->initial_point());
    }
    for (const auto& c : problem->constraints()) blocks.push_back(c.get());
    for (const auto& c : problem->costs()) blocks.push_back(c.get());
  }
};

Fixture& Get(Formulation f) {
  static Fixture paper(kPaper), drive(kDrive);
  return f == kPaper ? paper : drive;
}

// Arguments: formulation, block (constraints then costs), 0 values / 1 Jacobian / 2 Hessian.
void BM_Block(benchmark::State& state) {
  Fixture& f = Get(static_cast<Formulation>(state.range(0)));
  if (state.range(1) >= static_cast<int>(f.blocks.size())) {
    state.SkipWithError("no such block");
    return;
  }
  const nlp::Component& c = *f.blocks[state.range(1)];
  const int what = static_cast<int>(state.range(2));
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
  state.SetLabel((state.range(0) == kPaper ? "paper " : "drive ") + c.name() +
                 (what == 0   ? " values"
                  : what == 1 ? " jacobian"
                              : " hessian"));
}
BENCHMARK(BM_Block)
    ->ArgsProduct({{kPaper}, benchmark::CreateDenseRange(0, 6, 1), {0, 1, 2}})
    ->ArgsProduct({{kDrive}, benchmark::CreateDenseRange(0, 14, 1), {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mcdpr
