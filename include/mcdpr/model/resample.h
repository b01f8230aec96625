// SPDX-License-Identifier: BSD-3-Clause
// The same task on another time grid: N nodes and step dt, waypoints kept at the same times.
#pragma once

#include "mcdpr/model/scenario.h"

namespace mcdpr {

// steps: the new N (>= 2). dt: the new step, s; <= 0 keeps the task's duration (N-1) dt.
// Waypoint steps move to the node nearest their time, at least one step after the previous one.
Scenario Resampled(const Scenario& scenario, int steps, double dt = 0);

}  // namespace mcdpr
