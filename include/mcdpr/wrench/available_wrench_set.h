// SPDX-License-Identifier: BSD-3-Clause
// The available wrench set (Eq. 7) of a point-mass platform as a list of facets, computed by the
// hyperplane-shifting method: the AWS is the zonotope {W t : lo <= t <= hi}; each facet is
// parallel to two non-parallel cable directions u_i, u_k, its normal is +-(u_i x u_k)/|u_i x u_k|
// and its offset is the support value sum_l max(n.u_l lo_l, n.u_l hi_l).
#pragma once

#include <vector>

#include "mcdpr/autodiff/vec3.h"
#include "mcdpr/wrench/tipping.h"

namespace mcdpr {

// Half-space n.f <= offset (n unit, F0, offset in N). Signed distance of f: offset - n.f.
struct Facet {
  Eigen::Vector3d normal;
  double offset = 0;
  int cable_a = -1;  // the two cables the facet is parallel to (-1 for degenerate-rank facets)
  int cable_b = -1;
};

struct AvailableWrenchSet {
  std::vector<Facet> facets;
  int rank = 0;  // dimension of the zonotope: 3 is a solid; below 3 it is flat and mu <= 0
};

// Support values of the box-constrained cable wrenches in the directions +n and -n:
//     h(+-n) = max over lo <= t <= hi of +-n.(W t) = sum_l +-c_l lo_l + (hi_l - lo_l) P(+-c_l),
// with c_l = n.u_l and P = positive_part. One function serves the exact AWS (P = max(., 0)) and
// the smooth NLP bound. Cables `skip_a`, `skip_b` (or -1) are left out: a facet normal is
// orthogonal to its own two cables, so they add nothing. `u(l)` returns cable l's direction.
template <class T, class Directions, class PositivePart>
void SupportBothSigns(const ad::V3<T>& n, const Directions& u, const T* lo, const T* hi, int m,
                      int skip_a, int skip_b, const PositivePart& positive_part, T* plus,
                      T* minus) {
  T fixed(0.0), up(0.0), down(0.0);
  for (int l = 0; l < m; ++l) {
    if (l == skip_a || l == skip_b) continue;
    const T c = ad::Dot(n, u(l));
    const T width = hi[l] - lo[l];
    fixed += c * lo[l];
    up += width * positive_part(c);
    down += width * positive_part(-c);
  }
  *plus = fixed + up;
  *minus = down - fixed;
}

// Signed distance (N, positive inside) from the wrench `vertex` to the facet with normal
// sign * (u_a x u_b) / |u_a x u_b|. Precondition: u_a and u_b are not parallel.
template <class T, class PositivePart>
T FacetSignedDistance(const ad::V3<T>* u, const T* lo, const T* hi, int m, int a, int b,
                      double sign, const Eigen::Vector3d& vertex,
                      const PositivePart& positive_part) {
  const ad::V3<T> v = ad::Cross(u[a], u[b]);
  const ad::V3<T> n = v * (sign / ad::Norm(v));
  T plus, minus;
  SupportBothSigns(
      n, [&](int l) { return u[l]; }, lo, hi, m, a, b, positive_part, &plus, &minus);
  return plus - ad::Dot(n, vertex);
}

// Facets of {W t : lo <= t <= hi} for the unit cable directions u (columns of W, F0).
// Cables with hi - lo below 1e-12 N add no generator. Parallel generators are skipped in the
// pair enumeration (their sum is one generator). A flat zonotope (rank 2) gets its two plane
// facets (offsets equal up to sign) and the in-plane edges; rank 0 or 1 gets an enclosing box
// aligned with the generator, so the signed distances stay finite and non-positive.
// Preconditions: u.cols() == lo.size() == hi.size() >= 1, lo <= hi.
AvailableWrenchSet ComputeAvailableWrenchSet(const Eigen::Matrix3Xd& u, const Eigen::VectorXd& lo,
                                             const Eigen::VectorXd& hi);

}  // namespace mcdpr
