// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/wrench/capacity_margin.h"

#include <limits>

namespace mcdpr {

RequiredWrenchSet MakeRequiredWrenchSet(double mass, double gravity,
                                        const Eigen::Vector3d& disturbance) {
  return RequiredWrenchSet{Eigen::Vector3d(0, 0, mass * gravity), disturbance.cwiseAbs()};
}

CapacityMargin ComputeCapacityMargin(const AvailableWrenchSet& aws, const RequiredWrenchSet& rws) {
  CapacityMargin best;
  best.value = std::numeric_limits<double>::infinity();
  best.vertex = rws.center;
  for (int i = 0; i < static_cast<int>(aws.facets.size()); ++i) {
    const Facet& facet = aws.facets[i];
    // The vertex farthest along the normal is the one closest to (or farthest beyond) the facet.
    const Eigen::Vector3d vertex = rws.center + rws.half_width.cwiseProduct(facet.normal.unaryExpr(
                                                    [](double c) { return c >= 0 ? 1.0 : -1.0; }));
    const double distance = facet.offset - facet.normal.dot(vertex);
    if (distance < best.value) {
      best = CapacityMargin{distance, i, vertex};
    }
  }
  if (aws.facets.empty()) best.value = -std::numeric_limits<double>::infinity();
  return best;
}

}  // namespace mcdpr
