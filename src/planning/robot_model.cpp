// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/robot_model.h"

namespace mcdpr {

RobotModel MakeRobotModel(Scenario scenario) {
  RobotModel m;
  m.wrench = std::make_shared<const WrenchModel>(WrenchModelOf(scenario));
  m.keep_out = std::make_shared<const StaticKeepOut>(MakeStaticKeepOut(scenario));
  m.scenario = std::move(scenario);
  return m;
}

}  // namespace mcdpr
