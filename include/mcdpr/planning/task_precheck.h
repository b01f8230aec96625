// SPDX-License-Identifier: BSD-3-Clause
// What no plan can do, found before solving: bounds on what the cables can hold, where they
// reach, and how far the platform and the bases can move in the time they have. Each test is a
// necessary condition of every plan within the scenario's limits, so it never refuses a task that
// has one; a task it passes may still be infeasible for other reasons (obstacles, tipping, the
// margin), which the solve then finds.
#pragma once

#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/planning/plan.h"
#include "mcdpr/planning/robot_model.h"
#include "mcdpr/planning/transcription_planner.h"

namespace mcdpr {

// The farthest a base that starts at rest drives in time t (s) at speeds up to v (m/s) and
// accelerations up to a (m/s^2; infinite: none): full acceleration, then full speed.
double FarthestFromRest(double t, double v, double a);

// The violations no plan can avoid:
// - the cables, each pulling at most tension_max, cannot lift the platform's weight and the
//   required wrench's vertical disturbance anywhere (step 2, the first node the plan chooses);
// - every per-pose constraint the start configuration (task.start, the bases' starts and
//   start_headings) breaks: "step 1 (the start): capacity margin -12.3 N < zero 0 N";
// - for every waypoint:
//   - a cable that cannot reach down or up to it from its exit height: "waypoint P2 (step 32):
//     cable 3 length >= 0.7 m > length_max 0.6 m";
//   - cables that cannot hold the platform's weight there in any formation: each pulls up by at
//     most tension_max dz / L, its length L at least length_min and at least the hypotenuse of
//     dz and its base's distance, and the bases, min_base_distance apart, cannot all be near the
//     waypoint (the k-th nearest is at least the radius of the smallest disc holding k points
//     that far apart away). A waypoint just below the exit points needs short, steep cables that
//     the bases cannot all give;
//   - the platform's travel along an axis since the previous waypoint (or the start) above
//     max_speed times the time between them;
//   - a base that must travel farther than its bounds allow to come within its cable's reach of
//     the waypoint: from its start, at rest there, and from the reach of the previous waypoint.
// `formulation` is the base model whose bounds apply: the paper's point bases move at up to
// max_speed along each axis (sqrt(2) max_speed in all); differential-drive bases at up to
// max_speed and wheel_radius max_wheel_speed along their heading, accelerating at up to
// wheel_radius max_wheel_acceleration. The greedy planner's bases are the paper's.
std::vector<Violation> PrecheckTask(const RobotModel& model,
                                    Formulation formulation = Formulation::kPaper);

}  // namespace mcdpr
