// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/model/resample.h"

#include <algorithm>
#include <cmath>

namespace mcdpr {

Scenario Resampled(const Scenario& scenario, int steps, double dt) {
  Scenario s = scenario;
  const double duration = (scenario.task.steps - 1) * scenario.task.dt;
  s.task.steps = steps;
  s.task.dt = dt > 0 ? dt : duration / std::max(1, steps - 1);
  int previous = 1;
  for (Waypoint& w : s.task.waypoints) {
    const double t = (w.step - 1) * scenario.task.dt;
    w.step = std::max(previous + 1, 1 + static_cast<int>(std::lround(t / s.task.dt)));
    previous = w.step;
  }
  return s;
}

}  // namespace mcdpr
