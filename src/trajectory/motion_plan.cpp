// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/trajectory/motion_plan.h"

#include <algorithm>
#include <limits>

#include "mcdpr/trajectory/drive_profile.h"

namespace mcdpr {

MotionPlan ProfilePlan(const Scenario& scenario, Plan plan, double sample_rate,
                       const std::function<bool()>& keep_going) {
  return ProfilePlan(MakeRobotModel(scenario), std::move(plan), sample_rate, keep_going);
}

MotionPlan ProfilePlan(const RobotModel& robot, Plan plan, double sample_rate,
                       const std::function<bool()>& keep_going) {
  const Scenario& scenario = robot.scenario;
  const WrenchModel& model = *robot.wrench;
  MotionPlan out{scenario, std::move(plan), BaseMotion::kTrackPath, {}, {}, {}};
  // A stop is seen between the phases, and every 256 samples within the commands and the check.
  const auto stopped = [&] { return keep_going && !keep_going(); };
  if (out.plan.drive.empty()) {
    out.samples = MotionProfile(out.plan.nodes, scenario.task.dt).Sample(sample_rate);
  } else {
    out.base_motion = BaseMotion::kDrive;
    out.samples = DriveProfile(scenario.robot, out.plan.nodes, out.plan.drive, scenario.task.dt)
                      .Sample(sample_rate);
  }
  if (stopped()) return out;
  out.commands = MakeCommands(scenario, model, out.samples, out.base_motion, keep_going);
  if (stopped()) return out;
  MotionCheck check = CheckMotion(scenario, model, out.samples, out.commands, keep_going);
  if (stopped()) return out;
  out.plan.motion_checked = true;
  out.plan.motion_min_margin = std::numeric_limits<double>::infinity();
  for (const CommandSample& c : out.commands) {
    if (c.t > 0)
      out.plan.motion_min_margin = std::min(out.plan.motion_min_margin, c.capacity_margin);
  }
  out.plan.motion_violations = check.violations;
  out.plan.warnings = TractionWarnings(scenario, out.plan);
  out.sample_violations = std::move(check.per_sample);
  return out;
}

}  // namespace mcdpr
