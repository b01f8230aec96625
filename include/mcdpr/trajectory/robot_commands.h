// What the real robot is sent (Section IV): wheel speeds of each differential-drive base and
// lengths/speeds of each winch, from the sampled motion profile.
//
// Heading: a base's heading follows its path tangent; it drives backwards rather than turning on
// the spot when the tangent reverses (of the two headings along the tangent, the one closer to
// the current heading is taken); it holds its heading while stopped (speed below 1e-4 m/s); before
// its first motion it already has the heading of that motion.
#pragma once

#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/trajectory/motion_profile.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

struct BaseCommand {
  double heading = 0;                 // rad, unwrapped, about F0's z
  double speed = 0;                   // m/s along the heading (negative: backwards)
  double yaw_rate = 0;                // rad/s
  double wheel_left = 0;              // rad/s
  double wheel_right = 0;             // rad/s
  bool wheel_limit_exceeded = false;  // some wheel above max_wheel_speed
};

struct CableCommand {
  double length = 0;      // |A_j - P|, m
  double rate = 0;        // dL/dt, m/s
  double drum_angle = 0;  // rad reeled in since t = 0: (L(0) - L(t)) / drum_radius
  double drum_speed = 0;  // rad/s, -rate / drum_radius
};

struct CommandSample {
  double t = 0;
  std::vector<BaseCommand> bases;
  std::vector<CableCommand> cables;
  double capacity_margin = 0;  // exact mu at the sample, N
  Eigen::VectorXd tensions;    // a feasible tension vector, empty where none exists
};

std::vector<CommandSample> MakeCommands(const Scenario& scenario, const WrenchModel& model,
                                        const std::vector<MotionSample>& samples);

}  // namespace mcdpr
