// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/trajectory/replay_track.h"

#include <cmath>
#include <stdexcept>

#include "mcdpr/common/throw.h"
#include "mcdpr/model/configuration.h"

namespace mcdpr {

std::vector<std::size_t> ReplayIndices(const std::vector<double>& times, double rate) {
  MCDPR_THROW_UNLESS(std::isfinite(rate) && rate > 0, rate);
  std::vector<std::size_t> kept;
  if (times.empty()) return kept;
  kept.push_back(0);
  const double period = 1.0 / rate;
  for (std::size_t k = 1; k + 1 < times.size(); ++k) {
    if (times[k] - times[kept.back()] >= period - 1e-6) kept.push_back(k);
  }
  if (times.size() > 1) kept.push_back(times.size() - 1);
  return kept;
}

ReplayTrack PlannedTrack(const std::string& name, const MotionPlan& motion, double rate) {
  // The commands are made from the samples, one each: a motion without them (an interrupted
  // profile) has nothing the robot executes.
  ReplayTrack track{name, {}};
  if (motion.commands.size() != motion.samples.size()) return track;
  std::vector<double> times;
  times.reserve(motion.samples.size());
  for (const MotionSample& s : motion.samples) times.push_back(s.t);
  for (const std::size_t k : ReplayIndices(times, rate)) {
    const MotionSample& s = motion.samples[k];
    const CommandSample& c = motion.commands[k];
    ReplayFrame f;
    f.t = s.t;
    f.x = s.x;
    for (std::size_t j = 0; j < c.bases.size(); ++j) {
      const int b = static_cast<int>(j);
      Config::BaseOf(f.x, b) = c.bases[j].position;
      f.x(Config::Heading(b)) = c.bases[j].heading;
    }
    f.tensions = c.tensions.size() > 0 ? c.tensions : c.holding;
    f.capacity_margin = c.capacity_margin;
    track.frames.push_back(std::move(f));
  }
  return track;
}

}  // namespace mcdpr
