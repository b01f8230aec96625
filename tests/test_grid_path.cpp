// SPDX-License-Identifier: BSD-3-Clause
// The routing grid of the initial guess: shortest paths that keep out of every region, around a
// wall and through a gap, none where the target is walled off, the same path every time; and the
// resampling of a polyline by arc length.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mcdpr/planning/grid_path.h"

namespace mcdpr {
namespace {

KeepOutRegion Disc(const std::string& name, double x, double y, double r) {
  return {name, Eigen::Vector2d(x, y), Eigen::Vector2d(r, r), 2};
}

double Length(const std::vector<Eigen::Vector2d>& path) {
  double total = 0;
  for (std::size_t k = 1; k < path.size(); ++k) total += (path[k] - path[k - 1]).norm();
  return total;
}

// A wall of discs across x = 0 from y = -2 to y = 1.2 on a 6 m x 6 m floor: the way from
// (-1.5, 0) to (1.5, 0) goes round its end at y = 1.2 + r.
std::vector<KeepOutRegion> Wall() {
  std::vector<KeepOutRegion> wall;
  for (double y = -3.0; y <= 1.2 + 1e-9; y += 0.3) wall.push_back(Disc("w", 0, y, 0.25));
  return wall;
}

TEST(OccupancyGrid, TheShortestPathGoesRoundAWallAndKeepsOutOfEveryRegion) {
  const OccupancyGrid grid({-3, -3}, {3, 3}, Wall(), 0.05);
  const Eigen::Vector2d a(-1.5, 0), b(1.5, 0);
  EXPECT_FALSE(grid.SegmentFree(a, b));
  const std::optional<std::vector<Eigen::Vector2d>> path = grid.ShortestPath(a, b);
  ASSERT_TRUE(path.has_value());
  ASSERT_GE(path->size(), 3u);
  EXPECT_EQ(path->front(), a);
  EXPECT_EQ(path->back(), b);
  for (std::size_t k = 1; k < path->size(); ++k)
    EXPECT_TRUE(grid.SegmentFree((*path)[k - 1], (*path)[k])) << "segment " << k;
  // Round the wall's end (1.45 m up): at least the two straight legs to it, and line-of-sight
  // shortening leaves little more than that.
  const Eigen::Vector2d corner(0, 1.45);
  const double lower = (corner - a).norm() + (b - corner).norm();
  EXPECT_GE(Length(*path), lower - 0.05);
  EXPECT_LE(Length(*path), lower + 0.3);
}

// The shortening runs over the cells' centres, so that a free straight way keeps one corner: the
// centre of the target's cell, at most half a cell's diagonal off the line.
TEST(OccupancyGrid, AFreeStraightWayKeepsWithinACellOfTheLineAndAWalledTargetHasNone) {
  const double cell = 0.05;
  const OccupancyGrid open({-3, -3}, {3, 3}, {Disc("d", 0, 2, 0.5)}, cell);
  const std::optional<std::vector<Eigen::Vector2d>> straight = open.ShortestPath({-2, -1}, {2, -1});
  ASSERT_TRUE(straight.has_value());
  EXPECT_LE(straight->size(), 3u);
  EXPECT_GE(Length(*straight), 4.0);
  EXPECT_LE(Length(*straight), 4.0 + cell * std::sqrt(2.0));
  // A ring of discs around (1.5, 1.5), touching each other: nothing gets in.
  std::vector<KeepOutRegion> ring;
  for (int k = 0; k < 24; ++k) {
    const double angle = 2 * M_PI * k / 24;
    ring.push_back(Disc("r", 1.5 + std::cos(angle), 1.5 + std::sin(angle), 0.3));
  }
  const OccupancyGrid walled({-3, -3}, {3, 3}, ring, 0.05);
  EXPECT_TRUE(walled.Free({1.5, 1.5}));
  EXPECT_FALSE(walled.ShortestPath({-2, -2}, {1.5, 1.5}).has_value());
}

TEST(OccupancyGrid, TheSameQueryGivesTheSamePath) {
  const OccupancyGrid grid({-3, -3}, {3, 3}, Wall(), 0.05);
  const auto first = grid.ShortestPath({-1.5, -0.4}, {1.2, 0.7});
  const auto second = grid.ShortestPath({-1.5, -0.4}, {1.2, 0.7});
  ASSERT_TRUE(first && second);
  EXPECT_EQ(*first, *second);
}

TEST(OccupancyGrid, AnEndpointInsideARegionIsJoinedToTheNearestFreeCell) {
  const OccupancyGrid grid({-3, -3}, {3, 3}, {Disc("d", 0, 0, 0.5)}, 0.05);
  EXPECT_FALSE(grid.Free({0.1, 0}));
  const auto path = grid.ShortestPath({0.1, 0}, {2, 0});
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->back(), Eigen::Vector2d(2, 0));
  EXPECT_GE(path->size(), 2u);
}

TEST(ResampleByArcLength, PointsAreEvenlySpacedAlongThePolylineWithItsEnds) {
  const std::vector<Eigen::Vector2d> l = {{0, 0}, {3, 0}, {3, 1}};  // 4 m in all
  const std::vector<Eigen::Vector2d> q = ResampleByArcLength(l, 5);
  ASSERT_EQ(q.size(), 5u);
  EXPECT_EQ(q.front(), l.front());
  EXPECT_EQ(q.back(), l.back());
  EXPECT_TRUE(q[1].isApprox(Eigen::Vector2d(1, 0), 1e-12));
  EXPECT_TRUE(q[3].isApprox(Eigen::Vector2d(3, 0), 1e-12));
  // A polyline that does not move gives its one point, count times.
  const std::vector<Eigen::Vector2d> still = ResampleByArcLength({{1, 2}, {1, 2}}, 3);
  ASSERT_EQ(still.size(), 3u);
  for (const Eigen::Vector2d& p : still) EXPECT_EQ(p, Eigen::Vector2d(1, 2));
}

}  // namespace
}  // namespace mcdpr
