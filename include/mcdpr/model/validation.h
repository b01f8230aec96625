// SPDX-License-Identifier: BSD-3-Clause
// Semantic checks of a scenario (value ranges, geometry, task consistency). The loader reports
// syntax and types; this catches what is well-formed but wrong, for scenarios built in code too.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "mcdpr/common/validation_issue.h"
#include "mcdpr/model/scenario.h"

namespace mcdpr {

// FORMAT.md's defaults of a rigid platform's orientation bounds.
inline constexpr double kDefaultMaxTilt = 0.7853981633974483;  // pi/4, rad
inline constexpr double kDefaultMaxAngularSpeed = 0.5;         // rad/s

// Limits that keep a scenario inside what the tool can handle on a 24 GiB machine.
inline constexpr int kMaxSteps = 5000;
inline constexpr int kMaxBases = 64;
inline constexpr int kMaxCables = 64;  // over every base, in a general robot
inline constexpr int kMaxFootprintPoints = 64;
inline constexpr int kMaxFurniture = 1000;              // tables and obstacles together
inline constexpr std::size_t kMaxMovingObstacles = 16;  // each adds a row per point and base
inline constexpr std::size_t kMaxObstaclePathPoints = 10000;
inline constexpr std::size_t kMaxNameLength = 64;  // names of bases, tables, obstacles, waypoints
// Magnitudes beyond any MCDPR, refused so that no computation overflows or loses every digit:
// lengths and coordinates (m), masses (kg), gravity (m/s^2), tensions (N), speeds (m/s, rad/s),
// accelerations (rad/s^2), the time step (s), the task's duration (s), the objective weights.
inline constexpr double kMaxLength = 1e4;
inline constexpr double kMinMass = 1e-3, kMaxMass = 1e6;
inline constexpr double kMinGravity = 1e-2, kMaxGravity = 1e3;
inline constexpr double kMaxTension = 1e9;
inline constexpr double kMaxSpeed = 1e3;
inline constexpr double kMaxWheelSpeed = 1e4, kMaxWheelAcceleration = 1e6;
inline constexpr double kMinStep = 1e-3, kMaxDuration = 1e5;
inline constexpr double kMaxWeight = 1e9;
inline constexpr double kMaxFriction = 10;  // a Coulomb coefficient
inline constexpr double kMaxAngle = 1e3;    // rad

// All issues found, in key order; empty when the scenario is valid.
std::vector<ValidationIssue> ValidateScenario(const Scenario& scenario);

// What is wrong with a configuration given as input (Config's layout; a CSV row, a plan's node, a
// Python array): its first entry that is not finite or beyond the scenario's own limits
// (coordinates kMaxLength, headings kMaxAngle), named as "px", "b2y" or "b2 heading" with its
// value; empty when it is fine.
std::string ConfigurationProblem(const Eigen::VectorXd& x);

}  // namespace mcdpr
