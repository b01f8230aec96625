// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/task_precheck.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "../common/format.h"
#include "mcdpr/model/configuration.h"
#include "mcdpr/planning/plan_check.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {
namespace {

std::string Num(double v) { return detail::FormatNumber(v, 3); }

// A bound broken by more than rounding: the tests compare sums of the scenario's own numbers.
bool Exceeds(double needed, double allowed) { return needed > allowed * (1 + 1e-9) + 1e-9; }

// The horizontal distances from waypoint position p at which base j's cable reaches p:
// length_min <= |A_j - p| <= length_max with A_j at the exit height.
struct Reach {
  double inner = 0, outer = 0;  // m
};
Reach ReachOf(const Scenario& s, int j, const Eigen::Vector3d& p) {
  const double dz = s.robot.bases[j].exit_height - p.z();
  const CableLimits& c = s.robot.cables;
  return {std::sqrt(std::max(0.0, c.length_min * c.length_min - dz * dz)),
          std::sqrt(std::max(0.0, c.length_max * c.length_max - dz * dz))};
}

// The least distance from `from` to a point of the reach of p.
double DistanceToReach(const Reach& r, const Eigen::Vector2d& from, const Eigen::Vector3d& p) {
  const double rho = (from - p.head<2>()).norm();
  return std::max({0.0, rho - r.outer, r.inner - rho});
}

// The least radius of a disc that holds k points at least 1 apart (k >= 1): the proven optima
// of packing k points in a disc for k <= 9 (k = 2-5 on a polygon, 6 and 7 a pentagon or hexagon
// with its centre, 8 and 9 a heptagon or octagon with its centre), and the area bound beyond:
// k discs of radius 1/2 inside the disc of radius R + 1/2, so R >= (sqrt(k) - 1) / 2.
double PackingRadius(int k) {
  switch (k) {
    case 1:
      return 0;
    case 2:
      return 0.5;
    case 3:
      return 1 / std::sqrt(3.0);
    case 4:
      return 1 / std::sqrt(2.0);
    case 5:
      return 0.5 / std::sin(M_PI / 5);
    case 6:
    case 7:
      return 1;
    case 8:
      return 0.5 / std::sin(M_PI / 7);
    case 9:
      return 0.5 / std::sin(M_PI / 8);
    default:
      return 0.5 * (std::sqrt(static_cast<double>(k)) - 1);
  }
}

// The most vertical force the cables can hold the platform with at p, N. A cable of length L
// from an exit point dz above p pulls up by at most tension_max dz / L, and L is at least
// length_min and at least the hypotenuse of dz and its base's horizontal distance to p. The
// bases keep min_base_distance D apart, so the k-th nearest of them is at least
// PackingRadius(k) D from p. Each of those distances is given the base that pulls most from it:
// a bound for every formation.
double MostVerticalPull(const Scenario& s, const Eigen::Vector3d& p) {
  const CableLimits& c = s.robot.cables;
  double pull = 0;
  for (int k = 1; k <= s.robot.num_bases(); ++k) {
    const double rho = PackingRadius(k) * s.robot.min_base_distance;
    double most = 0;
    for (const BaseSpec& b : s.robot.bases) {
      const double dz = b.exit_height - p.z();
      if (dz > 0)
        most = std::max(most, c.tension_max * dz / std::max(c.length_min, std::hypot(dz, rho)));
    }
    pull += most;
  }
  return pull;
}

}  // namespace

double FarthestFromRest(double t, double v, double a) {
  if (a * t <= v) return 0.5 * a * t * t;
  return v * t - v * v / (2 * a);
}

std::vector<Violation> PrecheckTask(const RobotModel& m, Formulation formulation) {
  const Scenario& s = m.scenario;
  std::vector<Violation> out;
  // Each cable's force has a vertical part of at most tension_max.
  const int p = s.robot.num_bases();
  const double lift = p * s.robot.cables.tension_max;
  const double weight = s.robot.platform_mass * s.robot.gravity;
  const double demand = weight + std::abs(s.task.disturbance.z());
  if (Exceeds(demand, lift)) {
    out.push_back({2, ViolationKind::kCapacityMargin, demand - lift,
                   "step 2: capacity margin < 0 wherever the platform is: " + std::to_string(p) +
                       " cables x tension_max " + Num(s.robot.cables.tension_max) +
                       " N = " + Num(lift) + " N < the platform's weight " + Num(weight) +
                       " N + the vertical disturbance " + Num(std::abs(s.task.disturbance.z())) +
                       " N"});
  }
  // The first node is the scenario's start: what it breaks, every plan breaks.
  for (Violation& v : CheckPose(s, *m.wrench, StartState(s), "step 1 (the start)", 1, -1))
    out.push_back(std::move(v));
  const bool drive = formulation == Formulation::kDrive;
  const std::string bounds = drive ? "its speed and wheel acceleration bounds" : "max_speed";
  // The previous waypoint (none: the start) and its time.
  const Waypoint* previous = nullptr;
  for (const Waypoint& w : s.task.waypoints) {
    const std::string where = "waypoint " + w.name + " (step " + std::to_string(w.step) + "): ";
    const double t = (w.step - 1) * s.task.dt;
    const double t0 = previous ? (previous->step - 1) * s.task.dt : 0.0;
    const std::string since = previous ? "waypoint " + previous->name : "the start";
    bool vertical = true;
    for (int j = 0; j < p; ++j) {
      // Every cable reaches down from its exit height: it is at least that much long.
      const double shortest = std::abs(s.robot.bases[j].exit_height - w.position.z());
      if (shortest > s.robot.cables.length_max) {
        vertical = false;
        out.push_back({w.step, ViolationKind::kCableLength, shortest - s.robot.cables.length_max,
                       where + "cable " + std::to_string(j + 1) + " length >= " + Num(shortest) +
                           " m > length_max " + Num(s.robot.cables.length_max) + " m"});
      }
    }
    const Eigen::Vector3d from = previous ? previous->position : s.task.start;
    const double v_platform = s.planner.max_speed_platform;
    for (int a = 0; a < 3; ++a) {
      const double travel = std::abs(w.position[a] - from[a]), allowed = v_platform * (t - t0);
      if (!Exceeds(travel, allowed)) continue;
      out.push_back({w.step, ViolationKind::kSpeed, travel - allowed,
                     where + "platform travel along " + "xyz"[a] + " " + Num(travel) + " m since " +
                         since + " > " + Num(allowed) + " m at max_speed " + Num(v_platform) +
                         " m/s in " + Num(t - t0) + " s",
                     -1, Config::Platform(a)});
    }
    if (!vertical) {
      previous = &w;
      continue;
    }
    const double pull = MostVerticalPull(s, w.position);
    if (Exceeds(demand, pull)) {
      out.push_back({w.step, ViolationKind::kCapacityMargin, demand - pull,
                     where +
                         "capacity margin < 0 in every formation: its cables pull up by at "
                         "most " +
                         Num(pull) + " N (tension_max " + Num(s.robot.cables.tension_max) +
                         " N, cables at least length_min " + Num(s.robot.cables.length_min) +
                         " m long, bases min_base_distance " + Num(s.robot.min_base_distance) +
                         " m apart) < the platform's weight " + Num(weight) +
                         " N + the vertical disturbance " + Num(std::abs(s.task.disturbance.z())) +
                         " N"});
    }
    for (int j = 0; j < p; ++j) {
      const BaseSpec& b = s.robot.bases[j];
      const double speed =
          drive ? std::min(s.planner.max_speed_base, b.wheel_radius * b.max_wheel_speed)
                : std::sqrt(2.0) * s.planner.max_speed_base;
      const Reach reach = ReachOf(s, j, w.position);
      const std::string base = "base " + b.name + " must travel >= ";
      const std::string cable = " for cable " + std::to_string(j + 1) + " to reach it, > ";
      // From rest at its start.
      const double needed = DistanceToReach(reach, b.start, w.position);
      const double allowed =
          drive ? FarthestFromRest(t, speed, b.wheel_radius * b.max_wheel_acceleration) : speed * t;
      if (Exceeds(needed, allowed)) {
        out.push_back({w.step, ViolationKind::kSpeed, needed - allowed,
                       where + base + Num(needed) + " m from its start" + cable + Num(allowed) +
                           " m within " + bounds + " in " + Num(t) + " s",
                       -1, Config::Base(j, 0)});
        continue;
      }
      // From anywhere in the reach of the previous waypoint, at up to full speed.
      if (!previous) continue;
      const Reach before = ReachOf(s, j, previous->position);
      const double gap = std::max(
          0.0, (w.position - previous->position).head<2>().norm() - before.outer - reach.outer);
      if (Exceeds(gap, speed * (t - t0))) {
        out.push_back({w.step, ViolationKind::kSpeed, gap - speed * (t - t0),
                       where + base + Num(gap) + " m from the reach of " + since + cable +
                           Num(speed * (t - t0)) + " m within " + bounds + " in " + Num(t - t0) +
                           " s",
                       -1, Config::Base(j, 0)});
      }
    }
    previous = &w;
  }
  return out;
}

}  // namespace mcdpr
