// SPDX-License-Identifier: BSD-3-Clause
// The frames of a motion that the 3D replay of report.html shows (io/replay.h writes them): a
// planned, simulated or compared motion decimated to the replay's rate.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mcdpr/trajectory/motion_plan.h"

namespace mcdpr {

// Frames a second the replay keeps of a motion sampled faster (the command rate, 100 Hz by
// default): the viewer interpolates between them, and 25 Hz is smooth at every speed it offers.
inline constexpr double kReplayRate = 25.0;

struct ReplayFrame {
  double t = 0;                // s
  Eigen::VectorXd x;           // configuration, model/configuration.h's layout
  Eigen::VectorXd tensions;    // N, one per cable; empty where none is feasible
  double capacity_margin = 0;  // mu, N (NaN: unknown)
};

struct ReplayTrack {
  std::string name;  // "plan", "simulated", a planner's name
  std::vector<ReplayFrame> frames;
};

// The indices of `times` (increasing) that the replay keeps at `rate` Hz: the first, then each
// sample at least 1/rate after the last kept (within 1 us), and the last.
std::vector<std::size_t> ReplayIndices(const std::vector<double>& times, double rate = kReplayRate);

// What the robot executes of a motion: the platform of its samples, the bases at the poses of
// their commands (the wheel controllers' own, headings included), the commanded tensions (the
// feasible ones, else the winches' feedforward) and mu at each kept sample.
ReplayTrack PlannedTrack(const std::string& name, const MotionPlan& motion,
                         double rate = kReplayRate);

}  // namespace mcdpr
