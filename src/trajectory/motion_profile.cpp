// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/trajectory/motion_profile.h"

#include <cmath>
#include <stdexcept>

#include "mcdpr/common/throw.h"

namespace mcdpr {

MotionProfile::MotionProfile(const std::vector<Eigen::VectorXd>& nodes, double dt) {
  MCDPR_THROW_UNLESS(nodes.size() >= 2 && dt > 0, nodes.size(), dt);
  std::vector<double> times(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) times[i] = static_cast<double>(i) * dt;
  duration_ = times.back();
  for (int c = 0; c < nodes.front().size(); ++c) {
    std::vector<double> values(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) values[i] = nodes[i][c];
    splines_.emplace_back(times, values);
  }
}

MotionSample MotionProfile::At(double t) const {
  MotionSample s{t, Eigen::VectorXd(state_size()), Eigen::VectorXd(state_size()),
                 Eigen::VectorXd(state_size())};
  for (int c = 0; c < state_size(); ++c) {
    s.x[c] = splines_[c].Value(t);
    s.v[c] = splines_[c].Derivative(t);
    s.a[c] = splines_[c].SecondDerivative(t);
  }
  return s;
}

double SampleCount(double duration, double rate) {
  return std::floor(duration * rate + 1e-9) + 2;  // the end may add one past the floor
}

std::vector<double> SampleTimes(double duration, double rate) {
  MCDPR_THROW_UNLESS(rate > 0 && duration >= 0 && SampleCount(duration, rate) <= kMaxSamples,
                     duration, rate, kMaxSamples);
  const int count = static_cast<int>(std::floor(duration * rate + 1e-9));
  std::vector<double> out;
  for (int k = 0; k <= count; ++k) out.push_back(k / rate);
  if (out.back() < duration - 1e-12) out.push_back(duration);
  return out;
}

std::vector<MotionSample> MotionProfile::Sample(double rate) const {
  std::vector<MotionSample> out;
  for (double t : SampleTimes(duration_, rate)) out.push_back(At(t));
  return out;
}

}  // namespace mcdpr
