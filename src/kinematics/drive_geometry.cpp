// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/kinematics/drive_geometry.h"

#include "mcdpr/model/configuration.h"

namespace mcdpr {

drive::WheelGeometry WheelGeometryOf(const BaseSpec& base) {
  return {base.wheel_radius, base.wheel_separation};
}

drive::BaseInterval<double> BaseIntervalOf(const std::vector<Eigen::VectorXd>& nodes,
                                           const std::vector<DriveNode>& drive, int k, int j) {
  const WheelState& a = drive[k].wheels[j];
  const WheelState& b = drive[k + 1].wheels[j];
  return {nodes[k][Config::Base(j, 0)],
          nodes[k][Config::Base(j, 1)],
          nodes[k][Config::Heading(j)],
          {a.left, a.left_acceleration, b.left, b.left_acceleration},
          {a.right, a.right_acceleration, b.right, b.right_acceleration}};
}

}  // namespace mcdpr
