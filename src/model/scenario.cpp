// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/model/scenario.h"

namespace mcdpr {

std::vector<CableSpec> CablesOf(const BaseSpec& base) {
  if (!base.cables.empty()) return base.cables;
  return {CableSpec{base.name, Eigen::Vector3d(0, 0, base.exit_height), Eigen::Vector3d::Zero()}};
}

bool Robot::RigidPlatform() const {
  if (!platform_inertia.isZero()) return true;
  for (const BaseSpec& b : bases) {
    for (const CableSpec& c : b.cables) {
      if (!c.attachment.isZero()) return true;
    }
  }
  return false;
}

std::string GeneralKey(const Robot& robot) {
  if (!robot.platform_inertia.isZero()) return "robot.platform.inertia";
  for (std::size_t j = 0; j < robot.bases.size(); ++j) {
    const std::string path = "robot.bases[" + std::to_string(j) + "]";
    if (!robot.bases[j].cables.empty()) return path + ".cables";
    if (robot.bases[j].fixed) return path + ".fixed";
  }
  return {};
}

UnsupportedRobot::UnsupportedRobot(const Robot& robot)
    : std::invalid_argument(GeneralKey(robot) +
                            ": a general robot (examples/FORMAT.md, \"General robots\"): this "
                            "version reads and validates it, but evaluates, plans and simulates "
                            "only the paper's robots (a point-mass platform, one cable per mobile "
                            "base)") {}

// A rigid platform without its inertia has an attachment off its origin, so a cable list: the
// first general key is found either way.
bool Robot::General() const { return !GeneralKey(*this).empty(); }

}  // namespace mcdpr
