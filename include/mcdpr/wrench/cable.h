// SPDX-License-Identifier: BSD-3-Clause
// Cable geometry of a point-mass MCDPR: the exit point A_j sits on the z axis of base j at its
// exit height, and u_j is the unit vector from the platform P to A_j (Eq. 1).
#pragma once

#include "mcdpr/autodiff/vec3.h"

namespace mcdpr {

template <class T>
struct CableGeometry {
  ad::V3<T> u;  // unit direction from P to A_j
  T length;     // |A_j - P|, m
};

// Cable j for the platform at p (F0, m) and base reference point (bx, by) (F0, m).
// Precondition: P != A_j (a zero-length cable has no direction).
template <class T>
CableGeometry<T> MakeCable(const ad::V3<T>& p, const T& bx, const T& by, double exit_height) {
  ad::V3<T> d(bx - p.x, by - p.y, T(exit_height) - p.z);
  T length = ad::Norm(d);
  return {d * (1.0 / length), length};
}

}  // namespace mcdpr
