// SPDX-License-Identifier: BSD-3-Clause
// Keep-out regions: the superellipse of an inflated table contains the exact rounded rectangle,
// and does not inflate it by much more.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "mcdpr/model/geometry.h"
#include "mcdpr/planning/keep_out_region.h"

namespace mcdpr {
namespace {

struct TableCase {
  Eigen::Vector2d size;
  double inflation;
  double max_excess;  // m: what the superellipse may add; it grows with the table's elongation
};

class TableRegion : public ::testing::TestWithParam<TableCase> {};

TEST_P(TableRegion, ContainsTheExactRegionAndStaysClose) {
  const TableCase& c = GetParam();
  Environment env;
  env.tables.push_back(Table{"T", {1.0, -2.0}, c.size, 0.75});
  const KeepOutRegion r = MakeKeepOutRegions(env, c.inflation).front();
  EXPECT_EQ(r.exponent % 2, 0);
  double worst_excess = 0;
  for (int k = 0; k < 3600; ++k) {
    const double a = 2 * M_PI * k / 3600;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    // Walk out along the ray until outside the superellipse: that point must be outside the
    // exact inflated table, and not far beyond it.
    double lo = 0, hi = 10;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (r.Radius(r.center.x() + mid * dir.x(), r.center.y() + mid * dir.y()) < 1.0 ? lo : hi) = mid;
    }
    const Eigen::Vector2d q = r.center + hi * dir;
    const double clearance = DistanceToRectangle(q, r.center, c.size) - c.inflation;
    EXPECT_GE(clearance, -1e-9) << "angle " << a;
    worst_excess = std::max(worst_excess, clearance);
  }
  EXPECT_LT(worst_excess, c.max_excess) << "the superellipse is more conservative than expected";
  RecordProperty("worst_excess_m", std::to_string(worst_excess));
  std::printf("table %.2f x %.2f, inflation %.2f: q = %d, worst excess %.4f m\n", c.size.x(),
              c.size.y(), c.inflation, r.exponent, worst_excess);
}

INSTANTIATE_TEST_SUITE_P(Tables, TableRegion,
                         ::testing::Values(TableCase{{0.6, 0.6}, 0.3, 0.015},
                                           TableCase{{0.8, 0.6}, 0.3, 0.03},
                                           TableCase{{2.0, 0.4}, 0.3, 0.06},
                                           TableCase{{1.2, 0.8}, 0.1, 0.01}));

TEST(ObstacleRegion, DiscIsExact) {
  Environment env;
  env.obstacles.push_back(Obstacle{"O", {0.5, 0.5}, 0.3, 1.0});
  const KeepOutRegion r = MakeKeepOutRegions(env, 0.25).front();
  EXPECT_NEAR(r.Radius(0.5 + 0.55, 0.5), 1.0, 1e-12);
  EXPECT_NEAR(r.Radius(0.5, 0.5 - 1.1), 2.0, 1e-12);
}

// The distance of a segment to a box, against a fine sampling of the segment.
TEST(SegmentToBoxDistance, MatchesTheNearestSampleAndIsZeroWhenTheyMeet) {
  const Eigen::Vector2d lo(0, 0), hi(4, 3);
  const auto sampled = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    double best = 1e300;
    for (int k = 0; k <= 100000; ++k) {
      const Eigen::Vector2d q = a + (b - a) * (k / 100000.0);
      best = std::min(best, (q - q.cwiseMax(lo).cwiseMin(hi)).norm());
    }
    return best;
  };
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> cases = {
      {{-1, -1}, {5, 4}},    // through the box
      {{-2, 1}, {-1, 2}},    // beside its left side
      {{5, 5}, {7, 3}},      // off its top right corner
      {{6, -2}, {-2, 6}},    // passing its top right corner outside
      {{1, 5}, {3, 5}},      // above, parallel
      {{2, 1}, {2, 1}},      // a point inside
      {{10, 10}, {10, 10}},  // a point outside
      {{-3, 4}, {8, 1.0}}};  // across a corner region
  for (const auto& [a, b] : cases) {
    EXPECT_NEAR(SegmentToBoxDistance(a, b, lo, hi), sampled(a, b), 1e-4)
        << a.transpose() << " - " << b.transpose();
  }
}

TEST(CanReachTheRobot, AnObstacleCountsWhenItsPathComesWithinItsRadiusAndAnInflation) {
  Robot robot;
  robot.bases.resize(3);
  for (BaseSpec& b : robot.bases) b.radius = 0.25;
  Environment env;
  env.floor_min = Eigen::Vector2d(0, 0);
  env.floor_max = Eigen::Vector2d(5, 4);
  env.safety_margin = 0.05;
  MovingObstacle o;
  o.radius = 0.3;  // reach: 0.3 + 0.25 + 0.05 = 0.6 m from the floor box
  o.path = {{0.0, {-0.59, 2}}};
  EXPECT_TRUE(CanReachTheRobot(o, robot, env));
  o.path = {{0.0, {-0.61, 2}}};
  EXPECT_FALSE(CanReachTheRobot(o, robot, env));
  // Standing far away at both ends, it crosses the floor in between.
  o.path = {{0.0, {-10, 2}}, {5.0, {15, 2}}};
  EXPECT_TRUE(CanReachTheRobot(o, robot, env));
  o.path = {{0.0, {-10, -2}}, {5.0, {15, -2}}};
  EXPECT_FALSE(CanReachTheRobot(o, robot, env));
}

}  // namespace
}  // namespace mcdpr
