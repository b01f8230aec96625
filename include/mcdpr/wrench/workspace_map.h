// SPDX-License-Identifier: BSD-3-Clause
// The wrench-feasible workspace of the platform for fixed base positions: the capacity margin mu
// on a grid over the floor at one platform height (a designer's map of where the platform can go).
#pragma once

#include <Eigen/Core>
#include <functional>

#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

struct WorkspaceGrid {
  double z = 0;            // platform height of every grid point, F0, m
  Eigen::VectorXd xs, ys;  // grid coordinates, F0, m (increasing)
  // mu(xs[i], ys[k]) at (i, k), N; -inf where the AWS is empty
  Eigen::MatrixXd margin;
  Eigen::VectorXd bases;  // a configuration holding the fixed bases (its platform unused)
};

// Grid points from lo to hi in steps of `resolution` (the last one at most hi), m.
// Throws std::invalid_argument for resolution <= 0, hi < lo, or more than kMaxWorkspacePoints.
inline constexpr long kMaxWorkspacePoints = 4'000'000;  // 2000 x 2000: a 150 MB CSV
Eigen::VectorXd GridCoordinates(double lo, double hi, double resolution);

// mu at every grid point of the rectangle [lo, hi] at height z with the bases (positions and
// headings) of the configuration `bases`. Allocation-free per point
// (WrenchModel::CapacityMarginValue). `keep_going` is asked before each row of the grid; when it
// says stop, the grid is returned with the rows computed so far (the rest NaN).
WorkspaceGrid MapWorkspace(const WrenchModel& model, const Eigen::VectorXd& bases, double z,
                           const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double resolution,
                           const std::function<bool()>& keep_going = {});

}  // namespace mcdpr
