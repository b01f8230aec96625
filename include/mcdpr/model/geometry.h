// SPDX-License-Identifier: BSD-3-Clause
// Planar geometry of the environment seen by the bases, which are points once every table and
// obstacle is inflated by the base radius plus the safety margin (Section II.C).
#pragma once

#include <Eigen/Core>

#include "mcdpr/model/scenario.h"

namespace mcdpr {

// Euclidean distance from q to the axis-aligned rectangle (center, size); 0 inside. m.
double DistanceToRectangle(const Eigen::Vector2d& q, const Eigen::Vector2d& center,
                           const Eigen::Vector2d& size);

// Inflation distance for base j: radius + safety margin, m.
double Inflation(const BaseSpec& base, const Environment& env);

// Clearance of a base reference point q from the nearest inflated table or obstacle, m
// (negative inside). Also returns which one: index into tables, or tables.size() + obstacle index.
double InflatedClearance(const Eigen::Vector2d& q, double inflation, const Environment& env,
                         int* nearest = nullptr);

// Name of the table or obstacle with the index returned by InflatedClearance.
std::string ObstacleName(const Environment& env, int index);

// Centre of a moving obstacle at time t (s): linear between its path's points, its first point
// before them, its last after them.
Eigen::Vector2d CenterAt(const MovingObstacle& obstacle, double t);

// The obstacle where its path puts it at time t, as a standing cylinder.
Obstacle ObstacleAt(const MovingObstacle& obstacle, double t);

// Its velocity at time t, m/s: of the path's segment that starts at or before t (zero before the
// first point and from the last on).
Eigen::Vector2d VelocityAt(const MovingObstacle& obstacle, double t);

// The fastest the obstacle moves along its path, m/s (0 for a single point).
double MaxSpeed(const MovingObstacle& obstacle);

// Distance from the segment a-b to the rectangle [lo, hi] (0 when they meet), m.
double SegmentToBoxDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                            const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

// Whether the obstacle can ever touch a base or a cable of the robot: its centre's path, held at
// its ends, comes within radius + the widest base's inflation (or the safety margin, for a cable)
// of the floor box. Every base stays on the floor, and every cable runs between a base's exit and
// the platform, whose x and y are bounded by the floor too, so an obstacle that never comes that
// close leaves every constraint about it slack whatever the motion.
bool CanReachTheRobot(const MovingObstacle& obstacle, const Robot& robot, const Environment& env);

// Clearance of a base reference point q at time t from the nearest moving obstacle inflated by
// `inflation`, m (negative inside; +inf without moving obstacles), and which one (its index).
double MovingClearance(const Eigen::Vector2d& q, double t, double inflation, const Environment& env,
                       int* nearest = nullptr);

// How deep the straight segment a-b (F0, m) runs into the table's box (footprint x [0, height]):
// the length of its part inside, m; or into the obstacle's cylinder: the radius less the
// segment's least distance to the axis over the cylinder's height, m. 0 when it stays outside or
// only touches the surface; continuous in a and b, so that a cable leaving a volume takes the
// depth to 0. Exact (closed form): the dense check of a motion judges cables by it.
double SegmentDepthInTable(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Table& table);
double SegmentDepthInObstacle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Obstacle& obstacle);

}  // namespace mcdpr
