// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/platform_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../common/format.h"

namespace mcdpr {
namespace {

// The fractions f_i of a segment covered by its steps: f_i = min(cap_i, level) with the level
// such that they sum to 1 (water filling), so the steps are equal wherever the caps allow.
// Returns false, with the fractions scaled to cover the segment, when sum(cap) < 1.
bool EvenFractions(const std::vector<double>& cap, std::vector<double>& f) {
  f.assign(cap.size(), 0.0);
  double total = 0;
  for (double c : cap) total += c;
  if (total < 1) {
    for (std::size_t i = 0; i < cap.size(); ++i) f[i] = cap[i] / total;
    return false;
  }
  std::vector<double> sorted = cap;
  std::sort(sorted.begin(), sorted.end());
  // The level: the smallest caps are taken whole, the rest share what is left equally.
  double left = 1;
  double level = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const double share = left / static_cast<double>(sorted.size() - k);
    if (sorted[k] >= share) {
      level = share;
      break;
    }
    left -= sorted[k];
  }
  for (std::size_t i = 0; i < cap.size(); ++i) f[i] = std::min(cap[i], level);
  return true;
}

}  // namespace

std::vector<std::pair<int, Eigen::Vector3d>> KeyNodes(const Scenario& s) {
  std::vector<std::pair<int, Eigen::Vector3d>> keys = {{0, s.task.start}};
  for (const Waypoint& w : s.task.waypoints) keys.emplace_back(w.step - 1, w.position);
  return keys;
}

std::vector<Eigen::Vector3d> PlatformPath(const Scenario& s,
                                          const std::vector<Eigen::VectorXd>& speed_scale,
                                          std::vector<Violation>* blocked) {
  const auto keys = KeyNodes(s);
  std::vector<Eigen::Vector3d> path(s.task.steps, keys.back().second);
  const double reach = s.planner.max_speed_platform * s.task.dt;
  std::vector<double> cap, f;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const auto& [n0, p0] = keys[k];
    const auto& [n1, p1] = keys[k + 1];
    const Eigen::Vector3d d = p1 - p0;
    cap.assign(n1 - n0, std::numeric_limits<double>::infinity());
    for (int i = n0 + 1; i <= n1; ++i) {
      for (int a = 0; a < 3; ++a) {
        if (speed_scale.empty() || d[a] == 0) continue;
        cap[i - n0 - 1] = std::min(cap[i - n0 - 1], speed_scale[i][a] * reach / std::abs(d[a]));
      }
    }
    if (!EvenFractions(cap, f) && blocked) {
      const double needed = d.cwiseAbs().maxCoeff() / (n1 - n0) / s.task.dt;
      blocked->push_back({n1 + 1, ViolationKind::kSpeed, 0,
                          "platform cannot reach its waypoint at step " + std::to_string(n1 + 1) +
                              " within the speed caps (mean speed " +
                              detail::FormatNumber(needed, 3) + " m/s along its fastest axis)"});
    }
    path[n0] = p0;
    for (int i = n0 + 1; i < n1; ++i) path[i] = path[i - 1] + f[i - n0 - 1] * d;
    path[n1] = p1;
  }
  return path;
}

}  // namespace mcdpr
