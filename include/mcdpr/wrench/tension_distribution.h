// SPDX-License-Identifier: BSD-3-Clause
// Tension distribution: one tension vector t with W t = f inside the effective intervals.
//
// Criterion: t closest (2-norm) to the middle of the intervals, the constrained form of the
// classic closed-form method; it keeps every cable as far from slack and from tipping as the
// equilibrium allows. Solved exactly by a semismooth Newton method on the 3 dual variables.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace mcdpr {

struct TensionDistribution {
  bool feasible = false;
  Eigen::VectorXd tensions;  // N, empty when infeasible
  double residual = 0;       // |W t - f|, N
  int iterations = 0;
};

// Precondition: w is 3 x m, lo.size() == hi.size() == m, lo <= hi.
TensionDistribution DistributeTensions(const Eigen::Matrix3Xd& w, const Eigen::Vector3d& f,
                                       const Eigen::VectorXd& lo, const Eigen::VectorXd& hi);

}  // namespace mcdpr
