// SPDX-License-Identifier: BSD-3-Clause
// Smooth keep-out regions for the base reference points (Eq. 18 with tables as boxes).
//
// An inflated obstacle (cylinder + base radius + safety margin) is a disc: exact. An inflated
// table is a rectangle with rounded corners, which is not twice differentiable; it is replaced by
// an enclosing superellipse |dx/A|^q + |dy/B|^q <= 1 (even q up to 16, the one that
// over-inflates least), so the constraint is smooth and conservative: a point outside the
// superellipse is outside the exact inflated table. The constraint value is the superellipse
// "radius"
//     rho(q) = (|dx/A|^q + |dy/B|^q)^(1/q) >= 1,
// which grows like distance / size and keeps a useful gradient far from the region.
#pragma once

#include <string>
#include <vector>

#include "mcdpr/autodiff/jet.h"
#include "mcdpr/model/scenario.h"

namespace mcdpr {

struct KeepOutRegion {
  std::string name;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d semi_axes = Eigen::Vector2d::Ones();  // A, B, m
  int exponent = 2;                                     // q, even

  // rho of the point (x, y): < 1 inside, 1 on the boundary. Precondition: not the centre.
  template <class T>
  T Radius(const T& x, const T& y) const {
    using std::pow;
    return pow(RadiusPower(x, y) + 1e-300, 1.0 / exponent);
  }
  // rho^q, a polynomial: smooth at the centre too.
  template <class T>
  T RadiusPower(const T& x, const T& y) const {
    const T dx = (x - center.x()) * (1.0 / semi_axes.x());
    const T dy = (y - center.y()) * (1.0 / semi_axes.y());
    const T sx = dx * dx, sy = dy * dy;
    T px = sx, py = sy;
    for (int k = 2; k < exponent; k += 2) {
      px = px * sx;
      py = py * sy;
    }
    return px + py;
  }
};

// The keep-out regions of every table and obstacle for a base inflated by `inflation` (m).
std::vector<KeepOutRegion> MakeKeepOutRegions(const Environment& env, double inflation);

// The static keep-out regions of a scenario as the transcriptions use them: per base, inflated by
// Inflation(base, env); and for the cables the furniture's footprints inflated by the safety
// margin alone. Tables first, then obstacles. The superellipse fit samples each table's boundary
// some ten thousand times, so whoever builds many NLPs of one scenario (a replanner) builds these
// once.
struct StaticKeepOut {
  std::vector<std::vector<KeepOutRegion>> bases;
  std::vector<KeepOutRegion> footprints;
};
StaticKeepOut MakeStaticKeepOut(const Scenario& scenario);

}  // namespace mcdpr
