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

// Support value of the box-constrained cable wrenches in the direction n:
// max over lo <= t <= hi of n.(W t) = sum_l n.u_l lo_l + (hi_l - lo_l) PositivePart(n.u_l).
// One function serves the exact AWS (PositivePart = max(., 0)) and the smooth NLP bound.
template <class T, class PositivePart>
T SupportValue(const ad::V3<T>& n, const ad::V3<T>* u, const T* lo, const T* hi, int m,
               const PositivePart& positive_part) {
  T sum(0.0);
  for (int l = 0; l < m; ++l) {
    T c = ad::Dot(n, u[l]);
    sum += c * lo[l] + (hi[l] - lo[l]) * positive_part(c);
  }
  return sum;
}

// Signed distance (N, positive inside) from the wrench `vertex` to the facet with normal
// sign * (u_a x u_b) / |u_a x u_b|. Precondition: u_a and u_b are not parallel.
template <class T, class PositivePart>
T FacetSignedDistance(const ad::V3<T>* u, const T* lo, const T* hi, int m, int a, int b,
                      double sign, const Eigen::Vector3d& vertex,
                      const PositivePart& positive_part) {
  const ad::V3<T> v = ad::Cross(u[a], u[b]);
  const ad::V3<T> n = v * (sign / ad::Norm(v));
  return SupportValue(n, u, lo, hi, m, positive_part) - ad::Dot(n, vertex);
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
