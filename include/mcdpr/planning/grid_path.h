// SPDX-License-Identifier: BSD-3-Clause
// Shortest collision-free paths of one base reference point on the floor, on an 8-connected
// grid over the keep-out regions, then shortened by line-of-sight. Deterministic; used to route
// the planner's initial guess around the walls that overlapping inflated obstacles form.
#pragma once

#include <optional>
#include <vector>

#include "mcdpr/planning/keep_out_region.h"

namespace mcdpr {

class OccupancyGrid {
 public:
  // Cells of size `resolution` (m) over the floor; a cell is blocked when its centre is within
  // `margin` (in rho units) of a region.
  OccupancyGrid(const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max,
                std::vector<KeepOutRegion> regions, double resolution, double margin = 0.02);

  bool Free(const Eigen::Vector2d& q) const;
  // Straight segment a-b free (checked every resolution / 2)?
  bool SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  // Shortest path from a to b (both included), or nullopt when b cannot be reached. Endpoints
  // inside a region are joined to the nearest free cell.
  std::optional<std::vector<Eigen::Vector2d>> ShortestPath(const Eigen::Vector2d& a,
                                                           const Eigen::Vector2d& b) const;

 private:
  int Index(int ix, int iy) const { return iy * nx_ + ix; }
  Eigen::Vector2d Center(int ix, int iy) const;
  int NearestFreeCell(const Eigen::Vector2d& q) const;

  Eigen::Vector2d min_;
  double resolution_;
  int nx_ = 0, ny_ = 0;
  std::vector<KeepOutRegion> regions_;
  double margin_;
  std::vector<char> free_;
};

// Points at equal arc length along a polyline: count >= 2 points, first and last its ends.
std::vector<Eigen::Vector2d> ResampleByArcLength(const std::vector<Eigen::Vector2d>& path,
                                                 int count);

}  // namespace mcdpr
