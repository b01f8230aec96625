// Initial guesses for the direct transcription.
//
// Straight formation: the platform on straight segments through the waypoints at their steps,
// the bases keeping their start offsets to the platform. It runs into obstacles whenever the
// inflated obstacles form walls (scenario 1), so the planner uses the routed guess:
//  1. key poses: at every waypoint, a base configuration found by a two-node transcription
//     (node 0 the previous key pose, node 1 free with the platform at the waypoint, no speed
//     bound, base motion weighted by 1/steps as if spread over the steps between them),
//     tried from the carried formation and from it turned about the platform;
//  2. routes: each base goes from key pose to key pose along its shortest collision-free path
//     on the floor grid (grid_path.h), at constant speed over the steps in between.
#pragma once

#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/nlp/solver.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

struct InitialGuess {
  std::vector<Eigen::VectorXd> nodes;  // N states
  std::string method;
};

InitialGuess StraightFormationGuess(const Scenario& scenario);

InitialGuess RoutedGuess(const Scenario& scenario, const WrenchModel& model,
                         const NlpSolver& solver, const SolverOptions& options);

}  // namespace mcdpr
