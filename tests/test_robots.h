// SPDX-License-Identifier: BSD-3-Clause
// Robots and configurations built in code for the tests: MoPICK-like bases, any number of them.
#pragma once

#include <cmath>
#include <random>

#include "mcdpr/model/configuration.h"
#include "mcdpr/model/random_task.h"
#include "mcdpr/model/scenario.h"

namespace mcdpr::testing {

using mcdpr::MoPickBase;

// m bases on a circle of the given radius around `center`, platform mass 1 kg, 0..15 N cables.
inline Robot RingRobot(int m, const Eigen::Vector2d& center = {0, 0}, double radius = 1.0) {
  Robot r;
  r.gravity = 9.81;
  r.platform_mass = 1.0;
  r.cables = {0.0, 15.0, 0.3, 2.5};
  r.min_base_distance = 0.0;
  for (int j = 0; j < m; ++j) {
    const double a = 2 * M_PI * j / m + M_PI / 4;
    r.bases.push_back(MoPickBase("M" + std::to_string(j + 1),
                                 center + radius * Eigen::Vector2d(std::cos(a), std::sin(a))));
  }
  return r;
}

// A random configuration: bases scattered in a 4 m square, platform inside or near their hull;
// the bases parallel to F0, or at any heading drawn from `headings`.
inline Eigen::VectorXd RandomState(int m, std::mt19937& rng, std::mt19937* headings = nullptr) {
  std::uniform_real_distribution<double> base(-2.0, 2.0), plat(-1.0, 1.0), z(0.2, 1.1),
      heading(-M_PI, M_PI);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(Config::Size(m));
  x[0] = plat(rng);
  x[1] = plat(rng);
  x[2] = z(rng);
  for (int j = 0; j < m; ++j) {
    x[Config::Base(j)] = base(rng);
    x[Config::Base(j, 1)] = base(rng);
    if (headings) x[Config::Heading(j)] = heading(*headings);
  }
  return x;
}

inline Eigen::VectorXd StateOf(const Eigen::Vector3d& p, const std::vector<Eigen::Vector2d>& b) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(Config::Size(static_cast<int>(b.size())));
  x.head<3>() = p;
  for (std::size_t j = 0; j < b.size(); ++j) Config::BaseOf(x, j) = b[j];
  return x;
}

// The scenario with its bases replaced by `count` copies of its first one, on a circle of
// `radius` (m) about the start of the platform.
inline Scenario WithRingOfBases(Scenario s, int count, double radius) {
  const BaseSpec model = s.robot.bases[0];
  s.robot.bases.clear();
  for (int j = 0; j < count; ++j) {
    BaseSpec b = model;
    b.name = "M" + std::to_string(j + 1);
    const double a = 2 * M_PI / count * j;
    b.start = s.task.start.head<2>() + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
    s.robot.bases.push_back(b);
  }
  return s;
}

// Scenario 1 with P2 lowered and the cables shortened so that P2 is out of every cable's reach
// (0.7 m below the exit points, length_max 0.6 m).
// Scenario 1's cart: 0.3 m, 0.6 m high, crossing the floor from south to north between table T1
// and crate_a (x = 3.3 m) from t = 6 s to 18 s, while the bases pass there.
inline Scenario WithCrossingCart(Scenario s) {
  s.environment.moving_obstacles.push_back(
      {"cart", 0.3, 0.6, {{6.0, Eigen::Vector2d(3.3, -0.5)}, {18.0, Eigen::Vector2d(3.3, 5.5)}}});
  return s;
}

// Two moving obstacles crossing the start's bases slowly: a person taller than the exit points
// (the whole cable below its top) and a low cart.
inline Scenario WithCrossingObstacles(Scenario s) {
  const Eigen::Vector2d a = s.robot.bases[0].start, b = s.robot.bases[1].start;
  const double end = (s.task.steps - 1) * s.task.dt;
  s.environment.moving_obstacles.push_back(
      {"person",
       0.25,
       1.8,
       {{0.0, a + Eigen::Vector2d(0.2, -0.8)}, {end, a + Eigen::Vector2d(0.4, 1.5)}}});
  s.environment.moving_obstacles.push_back(
      {"cart",
       0.3,
       0.5,
       {{0.0, b + Eigen::Vector2d(0.9, 0.1)}, {end, b + Eigen::Vector2d(-0.6, 1.0)}}});
  return s;
}

inline Scenario WithUnreachableWaypoint(Scenario s) {
  s.robot.cables.length_max = 0.6;
  s.task.waypoints[1].position.z() = 0.5;
  return s;
}

}  // namespace mcdpr::testing
