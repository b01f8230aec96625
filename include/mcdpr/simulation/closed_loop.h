// SPDX-License-Identifier: BSD-3-Clause
// Closed-loop execution of a differential-drive plan in MuJoCo (orchestration/replanner.h): the
// moving obstacles move as they really do, and every period the replanner plans the next horizon
// again from the simulated state (platform position and velocity, each base's pose and wheel
// speeds) against each obstacle as it is seen then (its position and velocity, predicted at
// constant velocity). The controllers follow the revised motion from the replan's sample on. The
// replan happens at the sample's simulated time (the simulation waits for it), so the run depends
// on the simulation step and not on the machine's speed, unless a replan meets its wall-clock
// deadline.
#pragma once

#include <string>
#include <vector>

#include "mcdpr/nlp/solver.h"
#include "mcdpr/orchestration/replanner.h"
#include "mcdpr/simulation/simulator.h"

namespace mcdpr::sim {

struct ClosedLoopResult {
  SimulationResult simulation;
  std::vector<ReplanRecord> replans;
  // The motion as it was finally executed (the plan, revised) and its commands.
  std::vector<MotionSample> samples;
  std::vector<CommandSample> commands;
  bool stopped = false;  // a replan fell back to a stop: the task was not completed
};

// What is wrong with running a closed loop with these options at `rate` Hz: the replanner's own
// issues, and a period that is not a whole number of samples.
ValidationIssues ValidateClosedLoop(const ReplannerOptions& replanner, double rate);

// plan: a differential-drive plan of `scenario`, whose moving obstacles are what the plan was
// made for; `actual`: how they really move (same names, or others). rate: Hz of the samples and
// commands. Throws std::invalid_argument on a plan without rates or options ValidateClosedLoop
// refuses.
ClosedLoopResult SimulateClosedLoop(const Scenario& scenario, const Plan& plan,
                                    const std::vector<MovingObstacle>& actual, NlpSolver solver,
                                    const ReplannerOptions& replanner, double rate,
                                    const SimulationOptions& options = {});

// The acceptance checks of a closed-loop run in `world` (the obstacles as they really moved):
// those of Failures(world, summary), and a replan that stopped the robot (the task not completed).
std::vector<std::string> Failures(const Scenario& world, const ClosedLoopResult& loop);

// The replans' figures of merit (for sim.json and the report page).
struct ReplanSummary {
  int count = 0, replanned = 0, kept = 0, stopping = 0;
  double median_s = 0, worst_s = 0;  // wall time per replan
  int median_iterations = 0, worst_iterations = 0;
};
ReplanSummary Summarize(const std::vector<ReplanRecord>& replans);

// The robot's state as measured at a simulation sample, the accelerations (not measured) taken
// from `commanded`, its heading unwrapped next to the commanded one.
DriveState MeasuredState(const SimulationSample& measured, const DriveState& commanded);

}  // namespace mcdpr::sim
