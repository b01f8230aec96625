// SPDX-License-Identifier: BSD-3-Clause
// The files of `mcdpr compare` (one header row, SI units in the names):
//   compare.csv      one row per planner: status, objective, mu statistics, path lengths, the
//                    largest wheel acceleration, repairs, time
//   path_length.csv  Fig. 5: cumulative distance travelled against step, per planner and base
#pragma once

#include <string>
#include <vector>

#include "mcdpr/planning/plan_metrics.h"

namespace mcdpr::io {

struct ComparedPlan {
  std::string planner;
  const Plan* plan = nullptr;
  PlanMetrics metrics;
  double wall_time_s = 0;             // the whole planning run, s
  double max_wheel_acceleration = 0;  // of its wheel commands (LargestWheelAcceleration), rad/s^2
};

// Both need at least one plan; every plan has the robot's bases (names from `robot`).
std::string CompareCsv(const Robot& robot, const std::vector<ComparedPlan>& plans);
// Plans of different N are padded with their last value.
std::string PathLengthCsv(const Robot& robot, double dt, const std::vector<ComparedPlan>& plans);

}  // namespace mcdpr::io
