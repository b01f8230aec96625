// SPDX-License-Identifier: BSD-3-Clause
// A plan with its continuous motion: the samples of its motion profile, the robot's commands
// along them, and what the motion breaks between the nodes (motion_check.h).
#pragma once

#include <functional>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/planning/plan.h"
#include "mcdpr/planning/robot_model.h"
#include "mcdpr/trajectory/motion_check.h"

namespace mcdpr {

struct MotionPlan {
  Scenario scenario;  // the task as finally planned (steps and dt after any refinement)
  Plan plan;
  BaseMotion base_motion = BaseMotion::kTrackPath;  // kDrive when plan.drive is not empty
  std::vector<MotionSample> samples;
  std::vector<CommandSample> commands;
  std::vector<Violation> sample_violations;  // every violating sample of the motion, ungrouped
};

inline constexpr double kDefaultSampleRate = 100.0;  // Hz

// Motion, commands and checks of an existing plan (no planning): fills samples and commands and
// the plan's motion_violations and warnings. When keep_going returns false between its phases it
// returns what it has (the plan's motion_checked false).
MotionPlan ProfilePlan(const RobotModel& model, Plan plan, double sample_rate,
                       const std::function<bool()>& keep_going = {});
// The same of a scenario whose model is built here (MakeRobotModel).
MotionPlan ProfilePlan(const Scenario& scenario, Plan plan, double sample_rate,
                       const std::function<bool()>& keep_going = {});

}  // namespace mcdpr
