// SPDX-License-Identifier: BSD-3-Clause
// A robot's bases as the drive kinematics sees them: wheel geometry from the scenario, and one
// base's interval of motion from a plan's node configurations and rates. The NLP, the motion
// profile and the replanner read the same intervals.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mcdpr/kinematics/drive_kinematics.h"
#include "mcdpr/kinematics/drive_state.h"
#include "mcdpr/model/scenario.h"

namespace mcdpr {

drive::WheelGeometry WheelGeometryOf(const BaseSpec& base);

// Base j's motion over interval k of node configurations (model/configuration.h, headings
// included) and their rates.
drive::BaseInterval<double> BaseIntervalOf(const std::vector<Eigen::VectorXd>& nodes,
                                           const std::vector<DriveNode>& drive, int k, int j);

}  // namespace mcdpr
