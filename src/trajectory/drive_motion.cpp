// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/trajectory/drive_motion.h"

#include <cmath>

#include "mcdpr/common/throw.h"

namespace mcdpr {

DriveMotion::DriveMotion(DriveProfile plan) { pieces_.push_back({0.0, std::move(plan)}); }

void DriveMotion::Override(double from, DriveProfile profile, bool rests_after) {
  MCDPR_THROW_UNLESS(std::isfinite(from) && from >= pieces_.back().begin && !stopped_, from,
                     pieces_.back().begin, stopped_);
  // A piece that began later than `from` is replaced as a whole.
  while (pieces_.size() > 1 && pieces_.back().begin >= from) pieces_.pop_back();
  pieces_.push_back({from, std::move(profile)});
  stopped_ = rests_after;
}

double DriveMotion::duration() const {
  if (stopped_) return pieces_.back().begin + pieces_.back().profile.duration();
  return pieces_.front().profile.duration();
}

const DriveMotion::Piece& DriveMotion::PieceAt(double t, double* local) const {
  // The newest piece that covers t; the plan covers what no replan does, and a stop all after it.
  for (std::size_t k = pieces_.size(); k-- > 1;) {
    const Piece& piece = pieces_[k];
    const bool last_stop = stopped_ && k + 1 == pieces_.size();
    if (t >= piece.begin && (last_stop || t <= piece.begin + piece.profile.duration())) {
      *local = t - piece.begin;
      return piece;
    }
  }
  *local = t;
  return pieces_.front();
}

MotionSample DriveMotion::At(double t) const {
  double local = 0;
  const Piece& piece = PieceAt(t, &local);
  MotionSample m = piece.profile.At(local);
  if (local > piece.profile.duration()) {  // held at rest
    m.v.setZero();
    m.a.setZero();
  }
  m.t = t;
  return m;
}

DriveState DriveMotion::StateAt(double t) const {
  double local = 0;
  const Piece& piece = PieceAt(t, &local);
  return piece.profile.StateAt(local);
}

std::vector<MotionSample> DriveMotion::Sample(double rate, double from) const {
  std::vector<MotionSample> out;
  for (double t : SampleTimes(duration(), rate)) {
    if (t >= from - 1e-9) out.push_back(At(t));
  }
  return out;
}

}  // namespace mcdpr
