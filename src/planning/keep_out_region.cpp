// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/keep_out_region.h"

#include <cmath>
#include <limits>

#include "mcdpr/model/geometry.h"

namespace mcdpr {
namespace {

// Boundary points of the rectangle (half extents h) rounded by r, first quadrant (symmetric).
std::vector<Eigen::Vector2d> RoundedRectangleQuadrant(const Eigen::Vector2d& h, double r) {
  std::vector<Eigen::Vector2d> pts;
  constexpr int kSamples = 400;
  for (int i = 0; i <= kSamples; ++i) {
    const double s = static_cast<double>(i) / kSamples;
    pts.emplace_back(h.x() + r, s * h.y());  // right side
    pts.emplace_back(s * h.x(), h.y() + r);  // top side
    const double a = 0.5 * M_PI * s;         // corner arc
    pts.emplace_back(h.x() + r * std::cos(a), h.y() + r * std::sin(a));
  }
  return pts;
}

// Largest clearance (m) of the superellipse's boundary from the exact inflated table: how much
// the smooth region over-inflates, first quadrant by symmetry.
double WorstExcess(const KeepOutRegion& r, const Eigen::Vector2d& half, double inflation) {
  double worst = 0;
  constexpr int kSamples = 400;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = 0.5 * M_PI * i / kSamples;
    const Eigen::Vector2d q(r.semi_axes.x() * std::pow(std::cos(t), 2.0 / r.exponent),
                            r.semi_axes.y() * std::pow(std::sin(t), 2.0 / r.exponent));
    const Eigen::Vector2d outside = (q - half).cwiseMax(Eigen::Vector2d::Zero());
    worst = std::max(worst, outside.norm() - inflation);
  }
  return worst;
}

// The superellipse, over even q up to 16, that contains the rounded rectangle and over-inflates
// it least.
KeepOutRegion EnclosingSuperellipse(const Table& table, double inflation) {
  const Eigen::Vector2d half = 0.5 * table.size;
  const Eigen::Vector2d outer = half.array() + inflation;
  const std::vector<Eigen::Vector2d> boundary = RoundedRectangleQuadrant(half, inflation);
  KeepOutRegion best;
  double best_excess = std::numeric_limits<double>::infinity();
  for (int q = 4; q <= 16; q += 2) {
    KeepOutRegion region{table.name, table.center, outer, q};
    // Scale the axes so every boundary point of the exact region lies inside.
    double scale = 0;
    for (const Eigen::Vector2d& b : boundary) {
      scale = std::max(scale, region.Radius(table.center.x() + b.x(), table.center.y() + b.y()));
    }
    region.semi_axes = outer * (scale * (1 + 1e-9));
    const double excess = WorstExcess(region, half, inflation);
    if (excess < best_excess) best_excess = excess, best = region;
  }
  return best;
}

}  // namespace

std::vector<KeepOutRegion> MakeKeepOutRegions(const Environment& env, double inflation) {
  std::vector<KeepOutRegion> regions;
  for (const Table& t : env.tables) regions.push_back(EnclosingSuperellipse(t, inflation));
  for (const Obstacle& o : env.obstacles) {
    const double r = o.radius + inflation;
    regions.push_back(KeepOutRegion{o.name, o.center, Eigen::Vector2d(r, r), 2});
  }
  return regions;
}

StaticKeepOut MakeStaticKeepOut(const Scenario& scenario) {
  const Environment& env = scenario.environment;
  StaticKeepOut out;
  for (const BaseSpec& b : scenario.robot.bases) {
    out.bases.push_back(MakeKeepOutRegions(env, Inflation(b, env)));
  }
  out.footprints = MakeKeepOutRegions(env, env.safety_margin);
  return out;
}

}  // namespace mcdpr
