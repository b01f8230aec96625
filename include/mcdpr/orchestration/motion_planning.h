// SPDX-License-Identifier: BSD-3-Clause
// Plans a task and makes its continuous motion feasible: plan the nodes, build the motion profile,
// check it at the sampling rate, and while it breaks a constraint between the nodes:
//   1. repair, up to `max_repairs` times, warm-started from the plan:
//      - differential-drive bases (the NLP constrains the motion between the nodes): add a point
//        to the NLP at the worst violating sample of each broken constraint in each interval,
//        where every pose constraint then holds (a mesh refinement, as collocation codes do);
//      - bases planned as points (the paper's formulation, the greedy planner; the first and last
//        two Euler steps start with max_speed scaled by 0.5 and 0.8, since the spline's
//        zero-velocity ends would overshoot a full-speed step): tighten the bounds at the nodes
//        around each violating sample (max_speed scaled down by the overshoot, a margin inside
//        the floor and platform_z bounds and around the tables and obstacles as deep as the
//        bulge, the base slowed where it cannot track its path);
//   2. refine: plan again on a grid twice as fine (N - 1 doubled, dt halved, waypoints at the
//      same times), warm-started from the motion, up to `max_refinements` times, and repair again.
// A repair is kept when its nodes meet every constraint and it is no worse a verdict than the
// first plan (optimal, if the first one was). When options.keep_going stops the planner, the
// plan is returned as it stands, with no motion. What stays violated between the nodes is in the
// plan's motion_violations (with its time) and why the repairs stopped in its repair_note; the
// plan is then `infeasible` even when its nodes hold every constraint.
#pragma once

#include <functional>

#include "mcdpr/planning/planner.h"
#include "mcdpr/trajectory/motion_plan.h"

namespace mcdpr {

inline constexpr int kDefaultRepairs = 12;
inline constexpr int kDefaultRefinements = 0;

MotionPlan PlanMotion(const Planner& planner, const RobotModel& model,
                      const PlannerOptions& options, double sample_rate = kDefaultSampleRate,
                      int max_refinements = kDefaultRefinements, int max_repairs = kDefaultRepairs);
// The same of a scenario whose model is built here (MakeRobotModel).
MotionPlan PlanMotion(const Planner& planner, const Scenario& scenario,
                      const PlannerOptions& options, double sample_rate = kDefaultSampleRate,
                      int max_refinements = kDefaultRefinements, int max_repairs = kDefaultRepairs);

// Adds to tightening.check_times the worst violating sample of each pose constraint (plan_check.h)
// in each interval of the task's grid; returns how many times are new.
int AddCheckTimes(const Scenario& task, const std::vector<Violation>& sample_violations,
                  Tightening& tightening);

// Tightens `tightening` (sized for the task's N nodes if empty) at the nodes around the motion's
// violating samples; false when no violation is of a kind it can repair.
bool TightenAround(const Scenario& task, const std::vector<Violation>& sample_violations,
                   Tightening& tightening);

}  // namespace mcdpr
