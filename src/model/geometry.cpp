// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/model/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace mcdpr {

double DistanceToRectangle(const Eigen::Vector2d& q, const Eigen::Vector2d& center,
                           const Eigen::Vector2d& size) {
  const Eigen::Vector2d outside =
      ((q - center).cwiseAbs() - 0.5 * size).cwiseMax(Eigen::Vector2d::Zero());
  return outside.norm();
}

double Inflation(const BaseSpec& base, const Environment& env) {
  return base.radius + env.safety_margin;
}

double InflatedClearance(const Eigen::Vector2d& q, double inflation, const Environment& env,
                         int* nearest) {
  double best = std::numeric_limits<double>::infinity();
  int index = 0;
  auto consider = [&](double clearance) {
    if (clearance < best) {
      best = clearance;
      if (nearest) *nearest = index;
    }
    ++index;
  };
  for (const Table& t : env.tables) consider(DistanceToRectangle(q, t.center, t.size) - inflation);
  for (const Obstacle& o : env.obstacles) consider((q - o.center).norm() - o.radius - inflation);
  return best;
}

Eigen::Vector2d CenterAt(const MovingObstacle& obstacle, double t) {
  const std::vector<ObstacleWaypoint>& path = obstacle.path;
  if (path.empty()) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (!(t > path.front().t)) return path.front().position;  // NaN t: the first point
  if (t >= path.back().t) return path.back().position;
  const auto after = std::upper_bound(path.begin(), path.end(), t,
                                      [](double s, const ObstacleWaypoint& w) { return s < w.t; });
  const ObstacleWaypoint& b = *after;
  const ObstacleWaypoint& a = *(after - 1);
  const double w = (t - a.t) / (b.t - a.t);
  return a.position + w * (b.position - a.position);
}

Obstacle ObstacleAt(const MovingObstacle& obstacle, double t) {
  return {obstacle.name, CenterAt(obstacle, t), obstacle.radius, obstacle.height};
}

Eigen::Vector2d VelocityAt(const MovingObstacle& obstacle, double t) {
  const std::vector<ObstacleWaypoint>& path = obstacle.path;
  if (path.size() < 2 || !(t >= path.front().t) || t >= path.back().t)
    return Eigen::Vector2d::Zero();
  const auto after = std::upper_bound(path.begin(), path.end(), t,
                                      [](double s, const ObstacleWaypoint& w) { return s < w.t; });
  const ObstacleWaypoint& b = *after;
  const ObstacleWaypoint& a = *(after - 1);
  return (b.position - a.position) / (b.t - a.t);
}

double SegmentToBoxDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                            const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const auto point_to_box = [&](const Eigen::Vector2d& q) {
    return (q - q.cwiseMax(lo).cwiseMin(hi)).norm();
  };
  const auto point_to_segment = [&](const Eigen::Vector2d& q) {
    const Eigen::Vector2d d = b - a;
    const double len2 = d.squaredNorm();
    const double f = len2 > 0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (q - (a + f * d)).norm();
  };
  // Liang-Barsky: does the segment cross the box?
  double t0 = 0, t1 = 1;
  bool meets = true;
  for (int k = 0; k < 2 && meets; ++k) {
    const double d = b[k] - a[k];
    for (const auto& [p, q] : {std::pair(-d, a[k] - lo[k]), std::pair(d, hi[k] - a[k])}) {
      if (p == 0) {
        meets = meets && q >= 0;
      } else {
        const double t = q / p;
        if (p < 0) t0 = std::max(t0, t);
        if (p > 0) t1 = std::min(t1, t);
      }
    }
    meets = meets && t0 <= t1;
  }
  if (meets) return 0.0;
  double out = std::min(point_to_box(a), point_to_box(b));
  for (const Eigen::Vector2d& corner :
       {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())})
    out = std::min(out, point_to_segment(corner));
  return out;
}

bool CanReachTheRobot(const MovingObstacle& o, const Robot& robot, const Environment& env) {
  double reach = env.safety_margin;
  for (const BaseSpec& b : robot.bases) reach = std::max(reach, Inflation(b, env));
  reach += o.radius;
  const std::size_t n = o.path.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = o.path[k].position;
    const Eigen::Vector2d& b = o.path[k + 1 < n ? k + 1 : k].position;
    if (SegmentToBoxDistance(a, b, env.floor_min, env.floor_max) <= reach) return true;
  }
  return false;
}

double MaxSpeed(const MovingObstacle& obstacle) {
  double fastest = 0;
  for (std::size_t k = 1; k < obstacle.path.size(); ++k) {
    const ObstacleWaypoint &a = obstacle.path[k - 1], &b = obstacle.path[k];
    fastest = std::max(fastest, (b.position - a.position).norm() / (b.t - a.t));
  }
  return fastest;
}

double MovingClearance(const Eigen::Vector2d& q, double t, double inflation, const Environment& env,
                       int* nearest) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < env.moving_obstacles.size(); ++m) {
    const MovingObstacle& o = env.moving_obstacles[m];
    const double clearance = (q - CenterAt(o, t)).norm() - o.radius - inflation;
    if (clearance < best) {
      best = clearance;
      if (nearest) *nearest = static_cast<int>(m);
    }
  }
  return best;
}

std::string ObstacleName(const Environment& env, int index) {
  const int tables = static_cast<int>(env.tables.size());
  if (index < 0) return "none";
  if (index < tables) return "table " + env.tables[index].name;
  return "obstacle " + env.obstacles[index - tables].name;
}

double SegmentDepthInTable(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Table& table) {
  // Slab method on the box [center - size/2, center + size/2] x [0, height]: the part of the
  // segment inside is [t0, t1] of it.
  const Eigen::Vector3d lo(table.center.x() - 0.5 * table.size.x(),
                           table.center.y() - 0.5 * table.size.y(), 0.0);
  const Eigen::Vector3d hi(table.center.x() + 0.5 * table.size.x(),
                           table.center.y() + 0.5 * table.size.y(), table.height);
  double t0 = 0, t1 = 1;
  const Eigen::Vector3d d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] <= lo[k] || a[k] >= hi[k]) return 0;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return 0;
  }
  return (t1 - t0) * d.norm();
}

double SegmentDepthInObstacle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Obstacle& obstacle) {
  // Clip to the cylinder's height, then the distance of the planar segment to the axis.
  double t0 = 0, t1 = 1;
  const Eigen::Vector3d d = b - a;
  if (std::abs(d.z()) < 1e-15) {
    if (a.z() <= 0 || a.z() >= obstacle.height) return 0;
  } else {
    double ta = (0 - a.z()) / d.z(), tb = (obstacle.height - a.z()) / d.z();
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return 0;
  }
  const Eigen::Vector2d p0 = (a + t0 * d).head<2>(), p1 = (a + t1 * d).head<2>();
  const Eigen::Vector2d seg = p1 - p0;
  const double len2 = seg.squaredNorm();
  const double s = len2 > 0 ? std::clamp((obstacle.center - p0).dot(seg) / len2, 0.0, 1.0) : 0.0;
  return std::max(0.0, obstacle.radius - (p0 + s * seg - obstacle.center).norm());
}

}  // namespace mcdpr
