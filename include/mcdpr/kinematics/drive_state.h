// SPDX-License-Identifier: BSD-3-Clause
// The rates of a differential-drive robot (docs/formulation.md): with the node configurations
// they define the whole motion between the nodes (drive_kinematics.h).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mcdpr {

struct WheelState {
  double left = 0, right = 0;                            // wheel speeds, rad/s
  double left_acceleration = 0, right_acceleration = 0;  // rad/s^2
};
// The rates at one node of a differential-drive plan.
struct DriveNode {
  Eigen::Vector3d platform_velocity = Eigen::Vector3d::Zero();  // F0, m/s
  std::vector<WheelState> wheels;                               // per base
};
// The motion state of a differential-drive robot at one instant: where it is, its rates, and
// the platform's acceleration (which the rates do not hold). A replan starts from one and may end
// on one.
struct DriveState {
  Eigen::VectorXd config;  // model/configuration.h, headings included
  DriveNode rates;
  Eigen::Vector3d platform_acceleration = Eigen::Vector3d::Zero();  // m/s^2
};

}  // namespace mcdpr
