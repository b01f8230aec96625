// SPDX-License-Identifier: BSD-3-Clause
// Keep-out regions: the superellipse of an inflated table contains the exact rounded rectangle,
// and does not inflate it by much more.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mcdpr
