// SPDX-License-Identifier: BSD-3-Clause
// The figures of a run (the paper's Figs. 3-6, the margin profile and the workspace map), drawn
// with PLplot. Each function writes STEM.png and STEM.svg (1200 x 800 px; each file written to a
// temporary name and renamed, so no figure is ever partial) and returns the two paths; it throws
// std::runtime_error naming the file when one cannot be written. Axes in SI units (m, m/s, N, s),
// positions in F0.
#pragma once

#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/planning/plan.h"
#include "mcdpr/planning/plan_metrics.h"
#include "mcdpr/trajectory/motion_profile.h"
#include "mcdpr/trajectory/robot_commands.h"
#include "mcdpr/wrench/workspace_map.h"

namespace mcdpr::plot {

// Top view (Fig. 3): floor, tables and obstacles (true, and inflated by the largest base radius +
// safety margin, dashed), every base's path (the motion's samples, else the nodes) with its
// start and end, the platform's path with the waypoints labelled, and the formation (bases
// joined, cables to the platform) at the start and at every waypoint; equal axis scales.
std::vector<std::string> PlotPaths(const Scenario& scenario, const Plan& plan,
                                   const std::vector<MotionSample>& samples,
                                   const std::string& stem);

// Velocity profiles against time (Fig. 4): the platform's and every base's x and y (and the
// platform's z) velocity of the motion's samples, with the max_speed bounds and waypoint times.
std::vector<std::string> PlotVelocities(const Scenario& scenario,
                                        const std::vector<MotionSample>& samples,
                                        const std::string& stem);

// Capacity margin mu and the cable tensions against time: as the commands carry them (the wrench
// model's values at every sample of the motion: lines) and at the plan's nodes (markers), with
// zero, tension_min and tension_max marked and the waypoint times.
std::vector<std::string> PlotMargin(const Scenario& scenario, const Plan& plan,
                                    const std::vector<CommandSample>& commands,
                                    const std::string& stem);

// Cumulative base path length against the step for each planner (Fig. 5): the bases' total
// (thick) and each base (thin) in the planner's colour.
struct ComparedMetrics {
  std::string planner;
  PlanMetrics metrics;
};
std::vector<std::string> PlotComparison(const Scenario& scenario,
                                        const std::vector<ComparedMetrics>& plans,
                                        const std::string& stem);

// A simulated run against the plan (Fig. 6): the platform's position error, every cable tension,
// every base's tilt and caster lift against time, with the acceptance limits.
struct TrackingSeries {
  std::vector<double> t;                     // s
  std::vector<double> error;                 // m
  std::vector<std::vector<double>> tension;  // [cable][sample], N
  std::vector<std::vector<double>> tilt;     // [base][sample], rad
  std::vector<std::vector<double>> lift;     // [base][sample], m (highest caster above the floor)
  double max_error = 0.05;                   // m, the acceptance limit
  double tension_slack = 0.05;               // fraction above tension_max accepted
  double tilt_threshold = 0.0524;            // rad
  double lift_threshold = 0.002;             // m
};
std::vector<std::string> PlotTracking(const Scenario& scenario, const TrackingSeries& series,
                                      const std::string& stem);

// Heat map of mu over the grid (negative mu in its own red scale, the mu = 0 contour in black),
// with the fixed bases, the tables and obstacles drawn on top; equal axis scales.
std::vector<std::string> PlotWorkspace(const Scenario& scenario, const WorkspaceGrid& grid,
                                       const std::string& stem);

}  // namespace mcdpr::plot
