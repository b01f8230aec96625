// SPDX-License-Identifier: BSD-3-Clause
#include "qhull_facets.h"

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>

namespace mcdpr::testing {

std::vector<HullFacet> ConvexHullFacets(const std::vector<double>& points) {
  orgQhull::Qhull hull;
  hull.runQhull("", 3, static_cast<int>(points.size() / 3), points.data(), "");
  std::vector<HullFacet> facets;
  for (const orgQhull::QhullFacet& facet : hull.facetList()) {
    const orgQhull::QhullHyperplane plane = facet.hyperplane();
    facets.push_back(
        {{plane.coordinates()[0], plane.coordinates()[1], plane.coordinates()[2]}, plane.offset()});
  }
  return facets;
}

std::vector<HullFacetN> ConvexHullFacets(int dimension, const std::vector<double>& points) {
  orgQhull::Qhull hull;
  hull.runQhull("", dimension, static_cast<int>(points.size() / dimension), points.data(), "");
  std::vector<HullFacetN> facets;
  for (const orgQhull::QhullFacet& facet : hull.facetList()) {
    const orgQhull::QhullHyperplane plane = facet.hyperplane();
    facets.push_back({std::vector<double>(plane.coordinates(), plane.coordinates() + dimension),
                      plane.offset()});
  }
  return facets;
}

}  // namespace mcdpr::testing
