// SPDX-License-Identifier: BSD-3-Clause
// The robot's command files, written beside plan.json (one header row, SI units in the names):
//   trajectory.csv  t, platform xyz and velocity, every base's xy, heading, speed, yaw rate
//   wheels.csv      t, left and right wheel speed of every base, and a flag above max_wheel_speed
//   cables.csv      t, length, rate, drum angle, drum speed and tension of every cable, and mu
#pragma once

#include <string>
#include <vector>

#include "mcdpr/trajectory/motion_plan.h"

namespace mcdpr::io {

std::string TrajectoryCsv(const MotionPlan& motion);
std::string WheelsCsv(const MotionPlan& motion);
std::string CablesCsv(const MotionPlan& motion);

// The three files' names, and all three written atomically into the folder `dir` (which exists).
inline const std::vector<std::string> kMotionFiles = {"trajectory.csv", "wheels.csv", "cables.csv"};
void WriteMotionFiles(const std::string& dir, const MotionPlan& motion);

}  // namespace mcdpr::io
