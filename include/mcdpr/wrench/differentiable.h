// SPDX-License-Identifier: BSD-3-Clause
// Wrench quantities as functions of the configuration x (model/configuration.h), written on
// any scalar type so that ad::Jet1 / ad::Jet2 give their exact first and second derivatives.
// Used by the planner's constraints and checked against finite differences in the tests.
#pragma once

#include <algorithm>
#include <vector>

#include "mcdpr/wrench/cable.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

template <class T>
ad::V3<T> PlatformOf(const T* x) {
  return ad::V3<T>(x[0], x[1], x[2]);
}

// Cable j of configuration x.
template <class T>
CableGeometry<T> CableOf(const WrenchModel& model, const T* x, int j) {
  return MakeCable(PlatformOf(x), x[Config::Base(j, 0)], x[Config::Base(j, 1)],
                   model.exit_height(j));
}

template <class T>
HeadingDirection<T> HeadingOf(const T* x, int j) {
  return DirectionOf(x[Config::Heading(j)]);
}

// Tipping moment m_oj (Eq. 5) of edge `edge` of base j at cable tension t, N m.
template <class T>
T TippingMoment(const WrenchModel& model, const T* x, int j, int edge, const T& tension) {
  const TippingModel& tip = model.tipping(j);
  const ad::V3<T> u = CableOf(model, x, j).u;
  return tip.edges[edge].gravity_moment +
         TippingCableCoefficient(tip, tip.edges[edge], u, HeadingOf(x, j)) * tension;
}

// Upper end hi_j of the effective tension interval: min(tension_max, -a_o / b_o over b_o > 0).
// Piecewise smooth; its derivative is that of the active piece.
template <class T>
T TensionUpperBound(const WrenchModel& model, int j, const ad::V3<T>& u,
                    const HeadingDirection<T>& heading) {
  const TippingModel& tip = model.tipping(j);
  T hi(model.tension_max());
  for (const TippingEdge& edge : tip.edges) {
    const T b = TippingCableCoefficient(tip, edge, u, heading);
    if (ad::Value(b) > 0) {
      const T limit = T(-edge.gravity_moment) / b;
      if (ad::Value(limit) < ad::Value(hi)) hi = limit;
    }
  }
  return hi;
}

// Signed distance of `vertex` to the AWS facet (a, b, sign) at configuration x, with the exact
// effective intervals [tension_min, hi_j(x)] (valid scenarios keep every base's centre of gravity
// inside its footprint, so tipping never raises the lower bound).
template <class T>
T FacetSignedDistanceAt(const WrenchModel& model, const T* x, int a, int b, double sign,
                        const Eigen::Vector3d& vertex) {
  const int m = model.num_cables();
  std::vector<ad::V3<T>> u(m);
  std::vector<T> lo(m, T(model.tension_min())), hi(m);
  for (int j = 0; j < m; ++j) {
    u[j] = CableOf(model, x, j).u;
    hi[j] = TensionUpperBound(model, j, u[j], HeadingOf(x, j));
  }
  auto positive_part = [](const T& c) { return ad::Value(c) > 0 ? c : T(0.0); };
  return FacetSignedDistance(u.data(), lo.data(), hi.data(), m, a, b, sign, vertex, positive_part);
}

}  // namespace mcdpr
