// SPDX-License-Identifier: BSD-3-Clause
// Central finite differences, the reference every exact derivative in mcdpr is checked against.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>

namespace mcdpr::testing {

// Gradient of f at x by central differences with step cbrt(eps) * max(1, |x_i|).
inline Eigen::VectorXd CentralGradient(const std::function<double(const Eigen::VectorXd&)>& f,
                                       const Eigen::VectorXd& x) {
  const double base = std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::VectorXd g(x.size());
  for (int i = 0; i < x.size(); ++i) {
    const double h = base * std::max(1.0, std::abs(x[i]));
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    g[i] = (f(xp) - f(xm)) / (2 * h);
  }
  return g;
}

// Tolerance for comparing an exact derivative with CentralGradient: truncation error is
// O(h^2 f''') and round-off O(eps |f| / h); both scale with the size of the values.
inline double GradientTolerance(double scale) { return 1e-6 * std::max(1.0, scale); }

}  // namespace mcdpr::testing
