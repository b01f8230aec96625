// SPDX-License-Identifier: BSD-3-Clause
// The motion of a differential-drive plan as replanning revises it (orchestration/replanner.h): the
// plan's own profile, overridden from each replan's time by the profile of its horizon, which ends
// on the motion it replaced (its state there, rates and accelerations included), so that the
// motion stays continuous where the horizon ends. A stop overrides everything after it: the robot
// then rests where it stopped. Times are the task's, s.
#pragma once

#include <vector>

#include "mcdpr/trajectory/drive_profile.h"

namespace mcdpr {

class DriveMotion {
 public:
  explicit DriveMotion(DriveProfile plan);

  // From `from` on, `profile` (its t = 0 at `from`) until its end, then the motion as it was.
  // `rests_after`: the robot holds the profile's end for good (a stop).
  void Override(double from, DriveProfile profile, bool rests_after = false);

  // The plan's duration, or the end of a stop.
  double duration() const;
  // The motion at task time t (the sample's t is t), held at the end.
  MotionSample At(double t) const;
  DriveState StateAt(double t) const;
  // Samples at `rate` Hz (task times k / rate) from the first at or after `from` to the end.
  std::vector<MotionSample> Sample(double rate, double from = 0) const;
  bool stopped() const { return stopped_; }

 private:
  struct Piece {
    double begin = 0;
    DriveProfile profile;
  };
  // The piece that holds t and its local time.
  const Piece& PieceAt(double t, double* local) const;

  std::vector<Piece> pieces_;  // the plan first, then by begin
  bool stopped_ = false;
};

}  // namespace mcdpr
