// SPDX-License-Identifier: BSD-3-Clause
// The motion of a differential-drive plan (Plan::drive non-empty): sampled from the very
// functions its NLP constrained (drive_kinematics.h), so that trajectory.csv, wheels.csv and
// cables.csv are the optimised motion, not a curve fitted through its nodes.
#pragma once

#include <vector>

#include "mcdpr/kinematics/drive_kinematics.h"
#include "mcdpr/kinematics/drive_state.h"
#include "mcdpr/model/scenario.h"
#include "mcdpr/trajectory/motion_profile.h"

namespace mcdpr {

class DriveProfile {
 public:
  // nodes and drive: a plan's (N >= 2 of each), dt > 0 (s); first_dt > 0: the first interval's
  // length when it differs (a replan's horizon). Throws std::invalid_argument on mismatched sizes.
  DriveProfile(const Robot& robot, std::vector<Eigen::VectorXd> nodes, std::vector<DriveNode> drive,
               double dt, double first_dt = 0);

  double duration() const { return duration_; }
  // Configuration, velocity and acceleration at t (model/configuration.h; for a base: its
  // point's velocity and acceleration in F0 and its turn rate and angular acceleration).
  MotionSample At(double t) const;
  std::vector<MotionSample> Sample(double rate) const;
  // Base j's wheel speeds at t (rad/s; accelerations in rad/s^2).
  WheelState Wheels(double t, int j) const;
  // Configuration, rates and platform acceleration at t.
  DriveState StateAt(double t) const;

 private:
  // The interval holding t and the fraction of it.
  int Interval(double t, double* s) const;
  double Length(int k) const { return k == 0 ? first_dt_ : dt_; }

  std::vector<drive::WheelGeometry> geometry_;
  std::vector<Eigen::VectorXd> nodes_;
  std::vector<DriveNode> drive_;
  double dt_ = 0, first_dt_ = 0, duration_ = 0;
};

}  // namespace mcdpr
