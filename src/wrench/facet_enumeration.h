// SPDX-License-Identifier: BSD-3-Clause
// Internal: enumerates the facets of the zonotope {W t : lo <= t <= hi} without allocating, so
// that the facet list and the allocation-free capacity margin share one enumeration.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mcdpr/wrench/available_wrench_set.h"

namespace mcdpr::detail {

// Generators shorter than this (N) do not span the zonotope.
inline constexpr double kMinGenerator = 1e-12;
// |u_a x u_b| below this: the two unit directions are taken as parallel.
inline constexpr double kParallel = 1e-10;

// Calls visit(normal, offset, cable_a, cable_b) for every facet; returns the rank.
template <class Visit>
int ForEachFacet(const Eigen::Matrix3Xd& u, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                 Visit&& visit) {
  const int m = static_cast<int>(u.cols());
  auto active = [&](int l) { return hi[l] - lo[l] > kMinGenerator; };
  auto emit = [&](const Eigen::Vector3d& n, int a, int b) {
    auto direction = [&](int l) { return ad::V3<double>(u(0, l), u(1, l), u(2, l)); };
    auto positive_part = [](double c) { return std::max(c, 0.0); };
    double plus, minus;
    // Every cable counts here: degenerate-rank normals are not orthogonal to a pair.
    SupportBothSigns(ad::V3<double>(n.x(), n.y(), n.z()), direction, lo.data(), hi.data(), m, -1,
                     -1, positive_part, &plus, &minus);
    visit(n, plus, a, b);
    visit(Eigen::Vector3d(-n), minus, a, b);
  };

  // Rank: the first non-parallel active pair spans a plane; any active generator off it makes 3.
  auto find_plane = [&]() -> Eigen::Vector3d {
    for (int a = 0; a < m; ++a) {
      for (int b = a + 1; b < m; ++b) {
        if (!active(a) || !active(b)) continue;
        const Eigen::Vector3d v = u.col(a).cross(u.col(b));
        if (v.norm() > kParallel) return v.normalized();
      }
    }
    return Eigen::Vector3d::Zero();
  };
  const Eigen::Vector3d plane_normal = find_plane();
  const bool has_plane = plane_normal.squaredNorm() > 0;
  bool solid = false;
  if (has_plane) {
    for (int l = 0; l < m && !solid; ++l) {
      solid = active(l) && std::abs(plane_normal.dot(u.col(l))) > kParallel;
    }
  }

  if (solid) {
    for (int a = 0; a < m; ++a) {
      if (!active(a)) continue;
      for (int b = a + 1; b < m; ++b) {
        if (!active(b)) continue;
        const Eigen::Vector3d v = u.col(a).cross(u.col(b));
        const double norm = v.norm();
        if (norm > kParallel) emit(v / norm, a, b);
      }
    }
    return 3;
  }
  if (has_plane) {
    emit(plane_normal, -1, -1);
    for (int l = 0; l < m; ++l) {
      if (active(l)) emit(plane_normal.cross(u.col(l)).normalized(), l, -1);
    }
    return 2;
  }
  // Rank 0 or 1: an enclosing box aligned with the (single) generator direction.
  int gen = -1;
  for (int l = 0; l < m && gen < 0; ++l) {
    if (active(l)) gen = l;
  }
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  if (gen >= 0) {
    const Eigen::Vector3d d = u.col(gen);
    const Eigen::Vector3d e1 = d.unitOrthogonal();
    frame << d, e1, d.cross(e1);
  }
  for (int c = 0; c < 3; ++c) emit(frame.col(c), c == 0 ? gen : -1, -1);
  return gen >= 0 ? 1 : 0;
}

}  // namespace mcdpr::detail
