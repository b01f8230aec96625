// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/model/random_task.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mcdpr/model/geometry.h"
#include "mcdpr/model/resample.h"

namespace mcdpr {
namespace {

// SplitMix64 (Steele, Lea and Flood 2014): a fixed algorithm, so the tasks do not depend on the
// standard library.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(Next() >> 11) * 0x1.0p-53;
  }
  int Integer(int lo, int hi) {  // in [lo, hi]
    return lo + static_cast<int>(Next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  Eigen::Vector2d Offset(double r) { return {Uniform(-r, r), Uniform(-r, r)}; }

 private:
  std::uint64_t state_;
};

// Whether every base's start keeps out of the inflated tables and obstacles: a task whose robot
// starts inside furniture is no task a user writes.
bool StartsClear(const Scenario& s) {
  for (const BaseSpec& b : s.robot.bases) {
    if (InflatedClearance(b.start, Inflation(b, s.environment), s.environment) < 0.02) return false;
  }
  return true;
}

}  // namespace

BaseSpec MoPickBase(const std::string& name, const Eigen::Vector2d& start) {
  BaseSpec b;
  b.name = name;
  b.start = start;
  b.exit_height = 1.2;
  b.radius = 0.25;
  b.mass = 9.0;
  b.cog = {0.0, 0.0, 0.35};
  b.footprint = {{0.15, -0.15}, {0.15, 0.15}, {-0.15, 0.15}, {-0.15, -0.15}};
  b.wheel_radius = 0.035;
  b.wheel_separation = 0.23;
  b.max_wheel_speed = 20.0;
  return b;
}

Scenario VariantOf(const Scenario& task, std::uint64_t seed) {
  Draws d(seed);
  Scenario s = task;
  s.name = task.name + "_variant_" + std::to_string(seed);
  const PlannerSettings& pl = s.planner;
  for (Waypoint& w : s.task.waypoints) {
    w.position.head<2>() += d.Offset(0.4);
    w.position.z() = std::clamp(w.position.z() + d.Uniform(-0.15, 0.15), pl.platform_z_min + 0.02,
                                pl.platform_z_max - 0.02);
  }
  // Each piece of furniture moves where it leaves the bases' starts clear (else it stays).
  const auto move = [&](Eigen::Vector2d& center) {
    const Eigen::Vector2d was = center;
    for (int tries = 0; tries < 20; ++tries) {
      center = was + d.Offset(0.3);
      if (StartsClear(s)) return;
    }
    center = was;
  };
  for (Table& t : s.environment.tables) move(t.center);
  for (Obstacle& o : s.environment.obstacles) move(o.center);
  for (BaseSpec& b : s.robot.bases) b.start_heading = d.Uniform(-M_PI, M_PI);
  s.robot.platform_mass *= d.Uniform(0.7, 1.3);
  const double duration = (s.task.steps - 1) * s.task.dt;
  const double dt = s.task.dt * d.Uniform(0.6, 1.6);
  const int steps = std::max(2, static_cast<int>(std::lround(duration / dt)) + 1);
  return Resampled(s, steps);
}

Scenario RandomRoom(std::uint64_t seed) {
  Draws d(seed);
  Scenario s;
  s.name = "room_" + std::to_string(seed);
  Environment& env = s.environment;
  env.floor_max = {d.Uniform(5.0, 9.0), d.Uniform(4.0, 7.0)};
  env.safety_margin = 0.05;
  Robot& r = s.robot;
  r.gravity = 9.81;
  r.platform_mass = d.Uniform(0.6, 1.2);
  r.cables = {0.0, 15.0, 0.3, 2.5};
  const int p = d.Integer(3, 8);
  const double ring = d.Uniform(0.9, 1.3);
  // Neighbours on the ring are 2 ring sin(pi / p) apart; the bound leaves them room to close in.
  r.min_base_distance = std::min(0.7, 1.6 * ring * std::sin(M_PI / p));
  const double edge = 1.4;  // m from the walls: the ring and its bases fit inside
  const Eigen::Vector2d start(d.Uniform(edge, env.floor_max.x() - edge),
                              d.Uniform(edge, env.floor_max.y() - edge));
  const double phase = d.Uniform(0, 2 * M_PI);
  for (int j = 0; j < p; ++j) {
    const double a = phase + 2 * M_PI * (j + d.Uniform(-0.1, 0.1)) / p;
    Eigen::Vector2d b = start + ring * Eigen::Vector2d(std::cos(a), std::sin(a));
    b = b.cwiseMax(Eigen::Vector2d::Constant(0.3))
            .cwiseMin(env.floor_max - Eigen::Vector2d::Constant(0.3));
    r.bases.push_back(MoPickBase("M" + std::to_string(j + 1), b));
    r.bases.back().max_wheel_acceleration = 25.0;  // the bundled scenarios' Kobuki
    r.bases.back().start_heading = d.Uniform(-M_PI, M_PI);
  }
  PlannerSettings& pl = s.planner;
  pl.max_speed_platform = 0.4;
  pl.max_speed_base = 0.4;
  pl.platform_z_min = 0.5;
  pl.platform_z_max = 1.15;
  Task& t = s.task;
  t.start = {start.x(), start.y(), d.Uniform(0.7, 0.9)};
  t.dt = d.Uniform(0.5, 1.0);
  // Waypoints up to 3 m apart, inside the walls by `edge`; a table under some of them (the
  // platform a little above it, as for a pick), and time enough at half the top speed plus 3 s.
  const int count = d.Integer(2, 4);
  Eigen::Vector3d at = t.start;
  int step = 1;
  for (int w = 0; w < count; ++w) {
    Eigen::Vector2d xy;
    do {
      xy = {d.Uniform(edge, env.floor_max.x() - edge), d.Uniform(edge, env.floor_max.y() - edge)};
    } while ((xy - at.head<2>()).norm() > 3.0 || (xy - at.head<2>()).norm() < 0.5);
    double z = d.Uniform(0.75, 1.05);
    if (d.Uniform(0, 1) < 0.5) {
      const double height = d.Uniform(0.55, 0.75);
      env.tables.push_back({"T" + std::to_string(env.tables.size() + 1),
                            xy,
                            {d.Uniform(0.4, 0.8), d.Uniform(0.4, 0.8)},
                            height});
      if (StartsClear(s)) {
        z = std::max(z, height + 0.1);
      } else {
        env.tables.pop_back();
      }
    }
    const Eigen::Vector3d next(xy.x(), xy.y(), z);
    const double time = (next - at).norm() / (0.5 * pl.max_speed_platform) + 3.0;
    step += std::max(2, static_cast<int>(std::ceil(time / t.dt)));
    t.waypoints.push_back({"P" + std::to_string(w + 1), step, next});
    at = next;
  }
  t.steps = step;
  // Obstacles clear of the start and of every waypoint by more than the ring.
  const int obstacles = d.Integer(0, 3);
  for (int o = 0, tries = 0; o < obstacles && tries < 100; ++tries) {
    const Eigen::Vector2d c(d.Uniform(0.5, env.floor_max.x() - 0.5),
                            d.Uniform(0.5, env.floor_max.y() - 0.5));
    bool clear = (c - start).norm() > ring + 0.7;
    for (const Waypoint& w : t.waypoints)
      clear = clear && (c - w.position.head<2>()).norm() > ring + 0.7;
    if (!clear) continue;
    env.obstacles.push_back(
        {"O" + std::to_string(o + 1), c, d.Uniform(0.2, 0.35), d.Uniform(0.4, 0.8)});
    if (StartsClear(s)) {
      ++o;
    } else {
      env.obstacles.pop_back();
    }
  }
  return s;
}

Scenario SuiteTask(const std::vector<Scenario>& tasks, int index) {
  const std::uint64_t seed = 0x6d63647072ULL + static_cast<std::uint64_t>(index);  // "mcdpr"
  if (index % 2 == 1 || tasks.empty()) return RandomRoom(seed);
  return VariantOf(tasks[(index / 2) % tasks.size()], seed);
}

}  // namespace mcdpr
