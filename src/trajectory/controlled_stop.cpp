// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/trajectory/controlled_stop.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "mcdpr/kinematics/drive_geometry.h"
#include "mcdpr/model/configuration.h"

namespace mcdpr {

namespace {

// The stop of ControlledStop over 2 h: wheels and platform as described there.
DriveProfile StopOver(const Scenario& s, const DriveState& state, double h) {
  const int p = s.robot.num_bases();
  const double T = 2 * h;
  std::vector<Eigen::VectorXd> nodes(3, state.config);
  std::vector<DriveNode> rates(3);
  rates[0] = state.rates;
  // Per platform axis: P1, V1, P2 from the start's acceleration, the acceleration continuous
  // at the middle node and zero at the end (Hermite accelerations, drive_kinematics.h).
  Eigen::Matrix3d A;
  A << 6 / (h * h), -2 / h, 0, 0, 8 / h, -6 / (h * h), 6 / (h * h), 2 / h, -6 / (h * h);
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(A);
  for (int a = 0; a < 3; ++a) {
    const double P0 = state.config[Config::Platform(a)];
    const double V0 = state.rates.platform_velocity[a], A0 = state.platform_acceleration[a];
    const Eigen::Vector3d pv = lu.solve(
        Eigen::Vector3d(A0 + 6 * P0 / (h * h) + 4 * V0 / h, -6 * P0 / (h * h) - 2 * V0 / h, 0));
    nodes[1][Config::Platform(a)] = pv[0];
    rates[1].platform_velocity[a] = pv[1];
    nodes[2][Config::Platform(a)] = pv[2];
  }
  for (int j = 0; j < p; ++j) {
    const WheelState& w = state.rates.wheels[j];
    const drive::HermiteEnds<double> left{w.left, w.left_acceleration, 0, 0},
        right{w.right, w.right_acceleration, 0, 0};
    rates[1].wheels.push_back({drive::HermiteValue(left, T, 0.5),
                               drive::HermiteValue(right, T, 0.5), drive::HermiteRate(left, T, 0.5),
                               drive::HermiteRate(right, T, 0.5)});
    rates[2].wheels.push_back({});
    for (int i = 1; i < 3; ++i) {
      const drive::Pose2<double> pose = drive::PoseAt(BaseIntervalOf(nodes, rates, i - 1, j),
                                                      WheelGeometryOf(s.robot.bases[j]), h, 1.0);
      nodes[i].segment<3>(Config::Base(j)) << pose.x, pose.y, pose.theta;
    }
  }
  return DriveProfile(s.robot, nodes, rates, h);
}

// The largest ratio of a wheel speed, wheel acceleration, base speed or platform speed of the
// profile to its bound, sampled finely.
double LargestBoundRatio(const Scenario& s, const DriveProfile& profile) {
  constexpr int kSamples = 64;
  double worst = 0;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = profile.duration() * k / kSamples;
    const MotionSample m = profile.At(t);
    for (int a = 0; a < 3; ++a)
      worst = std::max(worst, std::abs(m.v[Config::Platform(a)]) / s.planner.max_speed_platform);
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      const BaseSpec& b = s.robot.bases[j];
      const WheelState w = profile.Wheels(t, j);
      worst = std::max({worst, std::abs(w.left) / b.max_wheel_speed,
                        std::abs(w.right) / b.max_wheel_speed,
                        std::abs(w.left_acceleration) / b.max_wheel_acceleration,
                        std::abs(w.right_acceleration) / b.max_wheel_acceleration,
                        m.v.segment<2>(Config::Base(j)).norm() / s.planner.max_speed_base});
    }
  }
  return worst;
}

}  // namespace

DriveProfile ControlledStop(const Scenario& s, const DriveState& state, double step) {
  // The shortest stop within every bound, else (a state past a bound that no stop cures) the one
  // of 2 .. 32 steps that exceeds them least.
  constexpr int kLongest = 32;
  std::optional<DriveProfile> best;
  double best_ratio = std::numeric_limits<double>::infinity();
  for (int steps = 2; steps <= kLongest; ++steps) {
    DriveProfile stop = StopOver(s, state, 0.5 * steps * step);
    const double ratio = LargestBoundRatio(s, stop);
    if (ratio <= 1 + 1e-9) return stop;
    if (ratio < best_ratio) {
      best_ratio = ratio;
      best = std::move(stop);
    }
  }
  return *best;
}

}  // namespace mcdpr
