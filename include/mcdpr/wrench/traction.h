// SPDX-License-Identifier: BSD-3-Clause
// Static traction of a wheeled base, beyond the paper: its tipping conditions (Eq. 5-6) ask only
// that a base does not tip, but a base whose casters roll freely is held in place only by the
// friction of its two drive wheels. The model is the simulation's (docs/simulation.md):
// frictionless casters at the footprint points, drive wheels at (0, +-wheel_separation/2) in the
// base frame, every contact on the floor; the cable acts at the exit point on the base z axis.
// The wheels then carry the whole horizontal cable force with no net yaw moment, each inside its
// own friction cone, under some non-negative share of the normal load that balances the moments
// (an ideal suspension could set any such share).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

struct TractionRequirement {
  // Least wheel-floor friction coefficient that holds the base at rest: +inf when no share of
  // the normal load balances the moments (the base tips whatever the friction), 0 when nothing
  // pulls horizontally.
  double friction = 0;
  double heading = 0;  // rad, the heading it was found for
  // N, the normal loads of the drive wheels (+y, -y) at which that friction holds: each wheel's
  // horizontal force over the friction coefficient.
  Eigen::Vector2d wheel_load = Eigen::Vector2d::Zero();
};

// For the base turned by `heading` (its x axis from F0's x axis, rad) under `cable_force`, the
// force of its cable on it (F0, N: the tension along the cable from A_j toward the platform).
TractionRequirement LeastWheelFriction(const BaseSpec& base, double gravity, double heading,
                                       const Eigen::Vector3d& cable_force);

// The same at the heading that needs the least friction (searched over every heading).
TractionRequirement LeastWheelFrictionOverHeadings(const BaseSpec& base, double gravity,
                                                   const Eigen::Vector3d& cable_force);

struct BaseTraction {
  TractionRequirement at_heading;  // the base at its heading in the configuration
  TractionRequirement best;        // the base at the heading that needs the least friction
};

// Every base of the configuration x (evaluated as `evaluation`) under the evaluation's tension
// vector; empty when the configuration has none (it is not wrench feasible).
std::vector<BaseTraction> TractionOf(const Robot& robot, const Eigen::VectorXd& x,
                                     const PoseEvaluation& evaluation);

}  // namespace mcdpr
