// SPDX-License-Identifier: BSD-3-Clause
// The facets of a 3-D convex hull by qhull, behind a plain interface: qhull 2020.2's C++ headers
// do not compile as C++20 (constructor template-ids), so only qhull_facets.cpp includes them and
// is compiled as C++17, and the tests that use it stay C++20 like mcdpr's headers.
#pragma once

#include <array>
#include <vector>

namespace mcdpr::testing {

struct HullFacet {
  std::array<double, 3> normal;  // outward, unit
  double offset;                 // normal . x + offset = 0 on the facet, < 0 inside
};

// `points`: x y z of each point, one after the other.
std::vector<HullFacet> ConvexHullFacets(const std::vector<double>& points);

// The same in `dimension` dimensions: each facet's outward unit normal and offset.
struct HullFacetN {
  std::vector<double> normal;
  double offset;
};
std::vector<HullFacetN> ConvexHullFacets(int dimension, const std::vector<double>& points);

}  // namespace mcdpr::testing
