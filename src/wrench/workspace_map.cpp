// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/wrench/workspace_map.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mcdpr {

Eigen::VectorXd GridCoordinates(double lo, double hi, double resolution) {
  if (!(resolution > 0)) throw std::invalid_argument("workspace grid: resolution must be > 0");
  if (!(hi >= lo)) throw std::invalid_argument("workspace grid: upper bound below lower bound");
  // The small allowance keeps hi itself when (hi - lo) is a multiple of resolution.
  const double steps = std::floor((hi - lo) / resolution + 1e-9);
  if (steps + 1 > static_cast<double>(kMaxWorkspacePoints)) {
    throw std::invalid_argument("workspace grid: more than " + std::to_string(kMaxWorkspacePoints) +
                                " points per axis");
  }
  const int n = static_cast<int>(steps) + 1;
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = lo + i * resolution;
  return v;
}

WorkspaceGrid MapWorkspace(const WrenchModel& model, const Eigen::VectorXd& bases, double z,
                           const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double resolution,
                           const std::function<bool()>& keep_going) {
  if (bases.size() != model.state_size()) {
    throw std::invalid_argument("MapWorkspace: a configuration of " + std::to_string(bases.size()) +
                                " entries for " + std::to_string(model.num_cables()) + " bases");
  }
  WorkspaceGrid g;
  g.z = z;
  g.bases = bases;
  g.xs = GridCoordinates(lo.x(), hi.x(), resolution);
  g.ys = GridCoordinates(lo.y(), hi.y(), resolution);
  if (static_cast<double>(g.xs.size()) * g.ys.size() > kMaxWorkspacePoints) {
    throw std::invalid_argument("workspace grid: more than " + std::to_string(kMaxWorkspacePoints) +
                                " points");
  }
  g.margin.setConstant(g.xs.size(), g.ys.size(), std::numeric_limits<double>::quiet_NaN());
  WrenchWorkspace ws = model.MakeWorkspace();
  Eigen::VectorXd x = bases;
  x[Config::Platform(2)] = z;
  for (int i = 0; i < g.xs.size(); ++i) {
    if (keep_going && !keep_going()) break;
    x[Config::Platform(0)] = g.xs[i];
    for (int k = 0; k < g.ys.size(); ++k) {
      x[Config::Platform(1)] = g.ys[k];
      g.margin(i, k) = model.CapacityMarginValue(x, ws);
    }
  }
  return g;
}

}  // namespace mcdpr
