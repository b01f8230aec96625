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

// Does the straight segment a-b (F0, m) pass through the table's box (footprint x [0, height])
// or the obstacle's cylinder? Used to report cables that cross furniture.
bool SegmentHitsTable(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Table& table);
bool SegmentHitsObstacle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Obstacle& obstacle);

}  // namespace mcdpr
