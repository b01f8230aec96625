// SPDX-License-Identifier: BSD-3-Clause
// Checks a Component's Jacobian and Hessian against central finite differences of its own
// values, and that every nonzero lies inside its declared sparsity pattern.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "mcdpr/nlp/component.h"

namespace mcdpr::testing {

struct DerivativeReport {
  double jacobian_error = 0;  // max |exact - FD| over all entries, relative to max(1, |FD|)
  double hessian_error = 0;
  int outside_pattern = 0;  // FD entries above 1e-7 that the pattern does not declare
};

inline Eigen::MatrixXd DenseJacobian(const nlp::Component& c, int n, std::span<const double> x,
                                     Eigen::MatrixXi* pattern = nullptr) {
  const int nnz = c.JacobianNonzeros();
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> values(nnz);
  c.JacobianStructure(rows, cols);
  c.JacobianValues(x, values);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(c.rows(), n);
  if (pattern) *pattern = Eigen::MatrixXi::Zero(c.rows(), n);
  for (int k = 0; k < nnz; ++k) {
    j(rows[k], cols[k]) += values[k];
    if (pattern) (*pattern)(rows[k], cols[k]) = 1;
  }
  return j;
}

inline DerivativeReport CheckDerivatives(const nlp::Component& c, const std::vector<double>& x0,
                                         const std::vector<double>& weights) {
  const int n = static_cast<int>(x0.size());
  const double base = std::cbrt(std::numeric_limits<double>::epsilon());
  DerivativeReport report;
  Eigen::MatrixXi pattern;
  const Eigen::MatrixXd jac = DenseJacobian(c, n, x0, &pattern);
  const Eigen::Map<const Eigen::VectorXd> w(weights.data(), c.rows());
  // Hessian of sum_r w_r g_r, declared lower triangle mirrored.
  Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(n, n);
  {
    const int nnz = c.HessianNonzeros();
    std::vector<int> rows(nnz), cols(nnz);
    std::vector<double> values(nnz);
    c.HessianStructure(rows, cols);
    c.HessianValues(x0, weights, values);
    for (int k = 0; k < nnz; ++k) {
      if (rows[k] < cols[k]) {
        report.hessian_error = std::numeric_limits<double>::infinity();  // not lower triangle
        return report;
      }
      hess(rows[k], cols[k]) += values[k];
      if (rows[k] != cols[k]) hess(cols[k], rows[k]) += values[k];
    }
  }
  std::vector<double> gp(c.rows()), gm(c.rows());
  for (int i = 0; i < n; ++i) {
    const double h = base * std::max(1.0, std::abs(x0[i]));
    std::vector<double> xp = x0, xm = x0;
    xp[i] += h;
    xm[i] -= h;
    c.Values(xp, gp);
    c.Values(xm, gm);
    for (int r = 0; r < c.rows(); ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * h);
      report.jacobian_error =
          std::max(report.jacobian_error, std::abs(jac(r, i) - fd) / std::max(1.0, std::abs(fd)));
      if (std::abs(fd) > 1e-7 && !pattern(r, i)) ++report.outside_pattern;
    }
    // A variable no row depends on (its values' differences above found none outside the
    // pattern) has a zero Hessian column: the declared one must be zero there, and the costly
    // differences of the Jacobian are skipped.
    if (pattern.col(i).sum() == 0) {
      for (int k = 0; k < n; ++k)
        report.hessian_error = std::max(report.hessian_error, std::abs(hess(k, i)));
      continue;
    }
    // The Hessian column from the exact gradients by a fourth-order central difference: the
    // second-order one's error h^2 g''' / 6 reaches 1e-5 in the sharp soft minima (logsumexp
    // with k = 50 over 30 cm discs: third derivatives near 1e6).
    std::vector<double> xpp = xp, xmm = xm;
    xpp[i] += h;
    xmm[i] -= h;
    const Eigen::VectorXd dp = DenseJacobian(c, n, xp).transpose() * w;
    const Eigen::VectorXd dm = DenseJacobian(c, n, xm).transpose() * w;
    const Eigen::VectorXd dpp = DenseJacobian(c, n, xpp).transpose() * w;
    const Eigen::VectorXd dmm = DenseJacobian(c, n, xmm).transpose() * w;
    const Eigen::VectorXd column = (8 * (dp - dm) - (dpp - dmm)) / (12 * h);
    for (int k = 0; k < n; ++k) {
      report.hessian_error = std::max(report.hessian_error, std::abs(hess(k, i) - column[k]) /
                                                                std::max(1.0, std::abs(column[k])));
    }
  }
  return report;
}

}  // namespace mcdpr::testing
