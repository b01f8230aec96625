// SPDX-License-Identifier: BSD-3-Clause
// Capacity margin mu (Eq. 8): the smallest signed distance, in newtons, from a vertex of the
// required wrench set (a box f_c +- delta) to a facet of the available wrench set; positive when
// every vertex is strictly inside.
#pragma once

#include "mcdpr/wrench/available_wrench_set.h"

namespace mcdpr {

// Required wrench set: the box center +- half_width (N, F0). The cables must produce it, so for
// the weight alone center = (0, 0, m g).
struct RequiredWrenchSet {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_width = Eigen::Vector3d::Zero();
};

// The RWS that balances a platform of mass m (kg) under gravity g (m/s^2), +- disturbance (N).
RequiredWrenchSet MakeRequiredWrenchSet(double mass, double gravity,
                                        const Eigen::Vector3d& disturbance);

struct CapacityMargin {
  double value = 0;        // mu, N (-infinity only for an empty facet list)
  int facet = -1;          // index into AvailableWrenchSet::facets of the limiting facet
  Eigen::Vector3d vertex;  // the limiting RWS vertex, N
};

// mu over the facets of aws. An empty facet list (empty AWS) gives -infinity.
CapacityMargin ComputeCapacityMargin(const AvailableWrenchSet& aws, const RequiredWrenchSet& rws);

}  // namespace mcdpr
