// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/wrench/available_wrench_set.h"

#include "facet_enumeration.h"

namespace mcdpr {

AvailableWrenchSet ComputeAvailableWrenchSet(const Eigen::Matrix3Xd& u, const Eigen::VectorXd& lo,
                                             const Eigen::VectorXd& hi) {
  AvailableWrenchSet aws;
  aws.rank =
      detail::ForEachFacet(u, lo, hi, [&](const Eigen::Vector3d& n, double offset, int a, int b) {
        aws.facets.push_back(Facet{n, offset, a, b});
      });
  return aws;
}

}  // namespace mcdpr
