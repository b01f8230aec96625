// SPDX-License-Identifier: BSD-3-Clause
// The platform's route through the waypoints when it is not optimised: straight segments from
// the start through every waypoint at its step, holding after the last one. Used by the
// straight-formation guess and by the greedy planner.
#pragma once

#include <utility>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/planning/plan.h"

namespace mcdpr {

// The key nodes: node 0 (0-based) with task.start, and every waypoint's node with its position.
std::vector<std::pair<int, Eigen::Vector3d>> KeyNodes(const Scenario& scenario);

// The N platform positions (F0, m). Along each segment the steps are as even as the per-node
// speed caps allow: node i moves at most speed_scale[i][a] * max_speed_platform * dt along axis
// a (speed_scale empty: no caps, i.e. equal steps). A segment the caps cannot cover in its steps
// is still covered (the steps scaled up in proportion) and reported in `blocked`, if given.
std::vector<Eigen::Vector3d> PlatformPath(const Scenario& scenario,
                                          const std::vector<Eigen::VectorXd>& speed_scale = {},
                                          std::vector<Violation>* blocked = nullptr);

}  // namespace mcdpr
