// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/wrench/tension_distribution.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace mcdpr {

// Dual of  min 1/2 |t - t_mid|^2  s.t.  W t = f,  lo <= t <= hi:  for the multiplier nu the inner
// minimiser is t(nu) = clamp(t_mid + W^T nu), and the concave dual D(nu) has gradient f - W t(nu).
// Newton steps on the free cables (those strictly inside their bounds), with a backtracking line
// search on D, converge in a few iterations; the last one is exact on the right active set.
TensionDistribution DistributeTensions(const Eigen::Matrix3Xd& w, const Eigen::Vector3d& f,
                                       const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const Eigen::VectorXd mid = 0.5 * (lo + hi);
  auto tensions_at = [&](const Eigen::Vector3d& nu) -> Eigen::VectorXd {
    return (mid + w.transpose() * nu).cwiseMax(lo).cwiseMin(hi);
  };
  auto dual = [&](const Eigen::Vector3d& nu, const Eigen::VectorXd& t) {
    return 0.5 * (t - mid).squaredNorm() - nu.dot(w * t - f);
  };
  const double tolerance = 1e-12 * std::max(1.0, f.norm());
  constexpr int kMaxIterations = 200;

  TensionDistribution out;
  Eigen::Vector3d nu = Eigen::Vector3d::Zero();
  Eigen::VectorXd t = tensions_at(nu);
  for (int it = 0; it < kMaxIterations; ++it) {
    const Eigen::Vector3d r = f - w * t;
    if (r.norm() <= tolerance) break;
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    const Eigen::VectorXd raw = mid + w.transpose() * nu;
    for (int l = 0; l < w.cols(); ++l) {
      if (raw[l] > lo[l] && raw[l] < hi[l]) h += w.col(l) * w.col(l).transpose();
    }
    // A small ridge keeps the step an ascent direction when fewer than 3 cables are free.
    h.diagonal().array() += 1e-12 * (1.0 + h.trace());
    const Eigen::Vector3d step = h.ldlt().solve(r);
    const double d0 = dual(nu, t);
    const double slope = r.dot(step);
    double alpha = 1.0;
    bool moved = false;
    for (int ls = 0; ls < 60 && !moved; ++ls, alpha *= 0.5) {
      const Eigen::Vector3d trial = nu + alpha * step;
      const Eigen::VectorXd tt = tensions_at(trial);
      if (dual(trial, tt) >= d0 + 1e-4 * alpha * slope) {
        nu = trial;
        t = tt;
        moved = true;
      }
    }
    out.iterations = it + 1;
    if (!moved) break;  // no ascent left: the equilibrium is out of reach
  }
  out.residual = (w * t - f).norm();
  out.feasible = std::isfinite(out.residual) && out.residual <= 1e-9;
  if (out.feasible) out.tensions = t;
  return out;
}

}  // namespace mcdpr
