// SPDX-License-Identifier: BSD-3-Clause
// The continuous motion of Section III.B: one CubicSpline per independent state (platform x, y,
// z and every base's x, y: 3 + 2p splines) through the N planned nodes at t_i = (i - 1) dt, with
// zero velocity and acceleration at both ends.
#pragma once

#include <vector>

#include "mcdpr/trajectory/cubic_spline.h"

namespace mcdpr {

// One instant of the motion: state x, velocity v and acceleration a in the layout of the
// configuration [p; b_1; ...; b_p] (F0; m, m/s, m/s^2).
struct MotionSample {
  double t = 0;
  Eigen::VectorXd x, v, a;
};

// The most samples a motion is sampled at (the profile, its commands and the dense check hold
// all of them, about 2.4 kB each with four bases, and each of those phases then takes about a
// second, the longest a Ctrl-C waits).
inline constexpr double kMaxSamples = 50'000;

// How many samples SampleTimes gives (NaN or above kMaxSamples for a duration or rate out of
// range: compare before sampling).
double SampleCount(double duration, double rate);

// Times from 0 to `duration` at `rate` Hz, the end included (s). Throws std::invalid_argument
// for a rate that is not > 0, a duration that is not finite and >= 0, or more than kMaxSamples.
std::vector<double> SampleTimes(double duration, double rate);

class MotionProfile {
 public:
  // nodes: N >= 2 states of equal size; dt > 0 (s).
  MotionProfile(const std::vector<Eigen::VectorXd>& nodes, double dt);

  double duration() const { return duration_; }
  int state_size() const { return static_cast<int>(splines_.size()); }
  MotionSample At(double t) const;
  // Samples at `rate` Hz from 0 to the end, the end included.
  std::vector<MotionSample> Sample(double rate) const;

 private:
  std::vector<CubicSpline> splines_;
  double duration_ = 0;
};

}  // namespace mcdpr
