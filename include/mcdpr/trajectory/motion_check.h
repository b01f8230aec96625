// SPDX-License-Identifier: BSD-3-Clause
// Feasibility between the nodes: every constraint checked on the sampled motion, not only at the
// nodes (the gap the paper names in Section IV.A). Violations of one constraint over a run of
// samples are reported once, with the time span and the worst sample.
#pragma once

#include <functional>
#include <vector>

#include "mcdpr/planning/plan.h"
#include "mcdpr/trajectory/robot_commands.h"

namespace mcdpr {

struct MotionCheck {
  std::vector<Violation> violations;  // constraints of the task broken between the nodes
  std::vector<Violation> per_sample;  // every violating sample, ungrouped
  int samples = 0;
};

// What identifies one constraint among a motion's violations: its kind, component and message
// with the numbers blanked (names such as M2 or T1 are kept).
std::string ConstraintKey(const Violation& violation);

// How far a base driven by its wheel commands may be from its planned position, m.
inline constexpr double kTrackingTolerance = 0.01;

// Per-pose constraints (plan_check.h) at every sample, the speed bounds on the spline's
// velocities, the tracking error of the wheel commands and their accelerations (against
// max_wheel_acceleration, between consecutive commands), and the cables' crossings of tables and
// obstacles (exact, geometry.h). Every one is a violation: the same verdict for every planner.
// Asks keep_going every 256 samples; when it says stop, the check so far is returned.
MotionCheck CheckMotion(const Scenario& scenario, const WrenchModel& model,
                        const std::vector<MotionSample>& samples,
                        const std::vector<CommandSample>& commands,
                        const std::function<bool()>& keep_going = {});

}  // namespace mcdpr
