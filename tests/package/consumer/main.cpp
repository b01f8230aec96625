// SPDX-License-Identifier: BSD-3-Clause
// Loads a scenario, evaluates the capacity margin of its start and plans it with the paper's
// formulation from one start: exits 0 when the plan holds every constraint at its nodes.
#include <cstdio>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "mcdpr/wrench/wrench_model.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const mcdpr::Scenario scenario = mcdpr::io::LoadScenarioFile(argv[1]);
  const mcdpr::WrenchModel model = mcdpr::WrenchModelOf(scenario);
  const double mu = model.Evaluate(mcdpr::StartState(scenario)).margin.value;
  mcdpr::PlannerOptions options;
  options.starts = 1;
  const mcdpr::Plan plan =
      mcdpr::TranscriptionPlanner(mcdpr::SolveWithIpopt, mcdpr::Formulation::kPaper)
          .Solve(scenario, options);
  std::printf("start mu %.4f N; plan %s, objective %.6f\n", mu,
              mcdpr::ToString(plan.status).c_str(), plan.objective);
  return mcdpr::Planned(plan.status) ? 0 : 1;
}
