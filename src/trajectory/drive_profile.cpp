// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/trajectory/drive_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mcdpr/common/throw.h"
#include "mcdpr/kinematics/drive_geometry.h"
#include "mcdpr/model/configuration.h"

namespace mcdpr {

DriveProfile::DriveProfile(const Robot& robot, std::vector<Eigen::VectorXd> nodes,
                           std::vector<DriveNode> drive, double dt, double first_dt)
    : nodes_(std::move(nodes)),
      drive_(std::move(drive)),
      dt_(dt),
      first_dt_(first_dt > 0 ? first_dt : dt) {
  MCDPR_THROW_UNLESS(nodes_.size() >= 2 && nodes_.size() == drive_.size() && dt > 0 &&
                         first_dt >= 0 && std::isfinite(first_dt),
                     nodes_.size(), drive_.size(), dt, first_dt);
  for (const BaseSpec& b : robot.bases) geometry_.push_back(WheelGeometryOf(b));
  duration_ = first_dt_ + dt * static_cast<double>(nodes_.size() - 2);
}

int DriveProfile::Interval(double t, double* s) const {
  const int last = static_cast<int>(nodes_.size()) - 2;
  if (t < first_dt_ || last == 0) {
    *s = std::clamp(t / first_dt_, 0.0, 1.0);
    return 0;
  }
  const double after = (t - first_dt_) / dt_;
  const int k = std::clamp(1 + static_cast<int>(std::floor(after)), 1, last);
  *s = std::clamp(after - (k - 1), 0.0, 1.0);
  return k;
}

MotionSample DriveProfile::At(double t) const {
  double s = 0;
  const int k = Interval(t, &s);
  const double h = Length(k);
  const int size = static_cast<int>(nodes_.front().size()), p = Config::NumBases(size);
  MotionSample out{t, Eigen::VectorXd(size), Eigen::VectorXd(size), Eigen::VectorXd(size)};
  for (int a = 0; a < 3; ++a) {
    const drive::HermiteEnds<double> e{nodes_[k][a], drive_[k].platform_velocity[a],
                                       nodes_[k + 1][a], drive_[k + 1].platform_velocity[a]};
    out.x[Config::Platform(a)] = drive::HermiteValue(e, h, s);
    out.v[Config::Platform(a)] = drive::HermiteRate(e, h, s);
    out.a[Config::Platform(a)] = drive::HermiteAcceleration(e, h, s);
  }
  for (int j = 0; j < p; ++j) {
    const drive::BaseInterval<double> b = BaseIntervalOf(nodes_, drive_, k, j);
    const drive::Pose2<double> pose = drive::PoseAt(b, geometry_[j], h, s);
    const drive::HermiteEnds<double> v = b.Speed(geometry_[j]), w = b.TurnRate(geometry_[j]);
    const double speed = drive::HermiteValue(v, h, s), accel = drive::HermiteRate(v, h, s);
    const double turn = drive::HermiteValue(w, h, s);
    const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
    out.x.segment<3>(Config::Base(j)) << pose.x, pose.y, pose.theta;
    out.v.segment<3>(Config::Base(j)) << speed * c, speed * sn, turn;
    out.a.segment<3>(Config::Base(j)) << accel * c - speed * turn * sn,
        accel * sn + speed * turn * c, drive::HermiteRate(w, h, s);
  }
  return out;
}

std::vector<MotionSample> DriveProfile::Sample(double rate) const {
  std::vector<MotionSample> out;
  for (double t : SampleTimes(duration_, rate)) out.push_back(At(t));
  return out;
}

WheelState DriveProfile::Wheels(double t, int j) const {
  double s = 0;
  const int k = Interval(t, &s);
  const drive::BaseInterval<double> b = BaseIntervalOf(nodes_, drive_, k, j);
  const double h = Length(k);
  return {drive::HermiteValue(b.left, h, s), drive::HermiteValue(b.right, h, s),
          drive::HermiteRate(b.left, h, s), drive::HermiteRate(b.right, h, s)};
}

DriveState DriveProfile::StateAt(double t) const {
  const MotionSample m = At(t);
  DriveState out;
  out.config = m.x;
  out.rates.platform_velocity = m.v.head<3>();
  out.platform_acceleration = m.a.head<3>();
  for (int j = 0; j < static_cast<int>(geometry_.size()); ++j)
    out.rates.wheels.push_back(Wheels(t, j));
  return out;
}

}  // namespace mcdpr
