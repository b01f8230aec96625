// SPDX-License-Identifier: BSD-3-Clause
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
// Its variants, one per start of the planner, differ in what decides the basin IPOPT lands in:
// which of the turned formations each key pose comes from, and which side of the straight line
// between two key poses each route passes (through a via point beside the line's middle, so
// that routes go round the other side of an obstacle wall).
#pragma once

#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/nlp/solver.h"
#include "mcdpr/planning/robot_model.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

struct InitialGuess {
  std::vector<Eigen::VectorXd> nodes;  // N states
  std::string method;
};

InitialGuess StraightFormationGuess(const Scenario& scenario);

enum class RouteSide {
  kShortest,  // the shortest path
  kLeft,      // through a point left of the straight line (seen from the leg's start)
  kRight,
};
std::string ToString(RouteSide side);  // "shortest", "left", "right"

struct GuessVariant {
  // The key pose from the formation_rank-th best of the turned formations at each waypoint
  // (the best available when fewer converged).
  int formation_rank = 0;
  RouteSide side = RouteSide::kShortest;
};
// Start 0 is {0, shortest}; then {0, left}, {0, right}, {1, shortest}, ...
GuessVariant VariantOfStart(int start);

InitialGuess RoutedGuess(const RobotModel& model, const NlpSolver& solver,
                         const SolverOptions& options, const GuessVariant& variant = {});

}  // namespace mcdpr
