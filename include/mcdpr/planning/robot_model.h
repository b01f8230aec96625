// SPDX-License-Identifier: BSD-3-Clause
// A scenario with the models derived from it, built once and passed down to everything that
// plans, checks and profiles it (as Pinocchio's Model is built once per robot): the wrench model
// of its robot and required wrench, and its bases' static keep-out regions in its room.
// Immutable: the derived models are shared, never rebuilt, by the repairs of a plan, its motion's
// profile and check, and the replans of a closed loop.
#pragma once

#include <memory>

#include "mcdpr/model/scenario.h"
#include "mcdpr/planning/keep_out_region.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

struct RobotModel {
  Scenario scenario;
  std::shared_ptr<const WrenchModel> wrench;
  std::shared_ptr<const StaticKeepOut> keep_out;

  const Robot& robot() const { return scenario.robot; }
  int num_bases() const { return scenario.robot.num_bases(); }
};

// The scenario's models (WrenchModelOf, MakeStaticKeepOut).
RobotModel MakeRobotModel(Scenario scenario);

}  // namespace mcdpr
