// Plans a task and makes its continuous motion feasible: plan the nodes, build the motion profile,
// check it at the sampling rate, and when it breaks a constraint between the nodes, plan again on
// a grid twice as fine (N - 1 doubled, dt halved, waypoints at the same times), warm-started from
// the motion, up to `max_refinements` times. What stays violated between the nodes is in the
// plan's motion_violations (with its time); the plan's status speaks of the nodes.
#pragma once

#include "mcdpr/planning/planner.h"
#include "mcdpr/trajectory/motion_check.h"

namespace mcdpr {

struct MotionPlan {
  Scenario scenario;  // the task as finally planned (steps and dt after any refinement)
  Plan plan;
  std::vector<MotionSample> samples;
  std::vector<CommandSample> commands;
};

inline constexpr double kDefaultSampleRate = 100.0;  // Hz
// Refinement does not repair the speed overshoot of the zero-velocity spline ends (see
// docs/motion.md), so by default the motion is checked and reported, not refined.
inline constexpr int kDefaultRefinements = 0;

MotionPlan PlanMotion(const Planner& planner, const Scenario& scenario,
                      const PlannerOptions& options, double sample_rate = kDefaultSampleRate,
                      int max_refinements = kDefaultRefinements);

// Motion, commands and checks of an existing plan (no planning): fills samples and commands and
// the plan's motion_violations and warnings.
MotionPlan ProfilePlan(const Scenario& scenario, Plan plan, double sample_rate);

}  // namespace mcdpr
