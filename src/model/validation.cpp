// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/model/validation.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "../common/format.h"
#include "mcdpr/model/configuration.h"
#include "mcdpr/model/geometry.h"

namespace mcdpr {
namespace {

std::string Fmt(double v) { return detail::FormatNumber(v); }

class Checker {
 public:
  void Require(bool ok, const std::string& path, const std::string& message) {
    if (!ok) issues.push_back({path, message});
  }
  void Positive(double v, const std::string& path) {
    Require(v > 0, path, "must be > 0 (got " + Fmt(v) + ")");
  }
  void NonNegative(double v, const std::string& path) {
    Require(v >= 0, path, "must be >= 0 (got " + Fmt(v) + ")");
  }
  void Finite(double v, const std::string& path) {
    Require(std::isfinite(v), path, "must be finite (got " + Fmt(v) + ")");
  }
  // |v| <= limit: beyond it the number is no physical value of an MCDPR.
  void AtMost(double v, double limit, const std::string& path) {
    Require(std::abs(v) <= limit, path,
            "magnitude " + Fmt(std::abs(v)) + " is above the limit of " + Fmt(limit));
  }
  void AtMost(const Eigen::Ref<const Eigen::VectorXd>& v, double limit, const std::string& path) {
    AtMost(v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff(), limit, path);
  }
  void InRange(double v, double lo, double hi, const std::string& path) {
    Require(v >= lo && v <= hi, path,
            "must be in " + Fmt(lo) + " .. " + Fmt(hi) + " (got " + Fmt(v) + ")");
  }
  std::vector<ValidationIssue> issues;
};

// Names go into CSV headers, MJCF attributes, HTML and messages: letters, digits and _ . - only,
// so that no writer has to quote them.
void CheckName(Checker& c, const std::string& name, const std::string& path) {
  const bool plain = !name.empty() && name.size() <= kMaxNameLength &&
                     std::all_of(name.begin(), name.end(), [](char ch) {
                       return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                              (ch >= '0' && ch <= '9') || ch == '_' || ch == '.' || ch == '-';
                     });
  c.Require(plain, path,
            "'" + (name.size() > kMaxNameLength ? name.substr(0, kMaxNameLength) + "..." : name) +
                "' is not a name: 1 to " + std::to_string(kMaxNameLength) +
                " letters, digits, '_', '.' or '-'");
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

void CheckFootprint(Checker& c, const BaseSpec& base, const std::string& path) {
  const auto& f = base.footprint;
  const int n = static_cast<int>(f.size());
  if (n < 3 || n > kMaxFootprintPoints) {
    c.Require(false, path + ".footprint",
              "needs 3 to " + std::to_string(kMaxFootprintPoints) + " contact points (got " +
                  std::to_string(n) + ")");
    return;
  }
  double extent = 0;
  for (const Eigen::Vector2d& q : f) extent = std::max(extent, q.cwiseAbs().maxCoeff());
  if (!(extent <= kMaxLength)) {
    c.AtMost(extent, kMaxLength, path + ".footprint");
    return;
  }
  // Two edges that are not neighbours must not meet: a bow-tie has no inside to stand on.
  for (int o = 0; o < n; ++o) {
    for (int q = o + 2; q < n; ++q) {
      if (o == 0 && q == n - 1) continue;  // neighbours through the closing edge
      const Eigen::Vector2d &a = f[o], &b = f[(o + 1) % n], &c0 = f[q], &d = f[(q + 1) % n];
      const bool apart_ab = Cross(b - a, c0 - a) * Cross(b - a, d - a) > 0;
      const bool apart_cd = Cross(d - c0, a - c0) * Cross(d - c0, b - c0) > 0;
      if (!apart_ab && !apart_cd) {
        c.Require(false, path + ".footprint",
                  "edges " + std::to_string(o + 1) + " and " + std::to_string(q + 1) +
                      " cross: the contact points must go round the footprint once");
        return;
      }
    }
  }
  // Counter-clockwise and convex: every turn is a strict left turn, and the polygon winds once.
  double area = 0;
  bool convex = true;
  for (int o = 0; o < n; ++o) {
    const Eigen::Vector2d& a = f[o];
    const Eigen::Vector2d& b = f[(o + 1) % n];
    const Eigen::Vector2d& d = f[(o + 2) % n];
    area += Cross(a, b);
    convex = convex && Cross(b - a, d - b) > 0;
  }
  if (area <= 0) {
    c.Require(false, path + ".footprint",
              "contact points must be counter-clockwise (they wind clockwise or enclose no area)");
    return;
  }
  double turning = 0;
  for (int o = 0; o < n; ++o) {
    const Eigen::Vector2d e1 = f[(o + 1) % n] - f[o];
    const Eigen::Vector2d e2 = f[(o + 2) % n] - f[(o + 1) % n];
    turning += std::atan2(Cross(e1, e2), e1.dot(e2));
  }
  convex = convex && std::abs(turning - 2 * M_PI) < 1e-6;
  c.Require(convex, path + ".footprint", "contact points must form a convex polygon");
  if (!convex) return;
  // The base must stand by itself: its centre of gravity strictly inside the footprint.
  bool inside = true;
  for (int o = 0; o < n; ++o) {
    inside = inside && Cross(f[(o + 1) % n] - f[o], base.cog.head<2>() - f[o]) > 0;
  }
  c.Require(inside, path + ".cog",
            "centre of gravity is not inside the footprint: the base would tip by itself");
}

// The robot's scalars: gravity, masses, the cables' bounds, the bases' spacing.
void CheckRobot(Checker& c, const Robot& r) {
  c.InRange(r.gravity, kMinGravity, kMaxGravity, "robot.gravity");
  c.InRange(r.platform_mass, kMinMass, kMaxMass, "robot.platform.mass");
  c.NonNegative(r.cables.tension_min, "robot.cables.tension_min");
  c.AtMost(r.cables.tension_max, kMaxTension, "robot.cables.tension_max");
  c.AtMost(r.cables.length_max, kMaxLength, "robot.cables.length_max");
  c.AtMost(r.min_base_distance, kMaxLength, "robot.min_base_distance");
  c.Require(r.cables.tension_max > r.cables.tension_min, "robot.cables.tension_max",
            "must be > tension_min (" + Fmt(r.cables.tension_max) +
                " <= " + Fmt(r.cables.tension_min) + ")");
  c.NonNegative(r.cables.length_min, "robot.cables.length_min");
  c.Require(r.cables.length_max > r.cables.length_min, "robot.cables.length_max",
            "must be > length_min (" + Fmt(r.cables.length_max) +
                " <= " + Fmt(r.cables.length_min) + ")");
  c.NonNegative(r.min_base_distance, "robot.min_base_distance");
}

// A fixed base (FORMAT.md, "General robots"): it never moves and cannot tip, so only its pose and
// winch matter; the mobile keys it may still carry (from base_defaults) must be valid.
void CheckFixedBase(Checker& c, const BaseSpec& b, const std::string& path) {
  c.AtMost(b.start, kMaxLength, path + ".start");
  c.Finite(b.start_heading, path + ".start_heading");
  c.AtMost(b.start_heading, kMaxAngle, path + ".start_heading");
  c.Positive(b.drum_radius, path + ".drum_radius");
  c.AtMost(b.drum_radius, kMaxLength, path + ".drum_radius");
  if (b.mass != 0) c.InRange(b.mass, kMinMass, kMaxMass, path + ".mass");
  c.AtMost(b.radius, kMaxLength, path + ".radius");
  c.NonNegative(b.radius, path + ".radius");
  c.AtMost(b.cog, kMaxLength, path + ".cog");
  for (const double v : {b.wheel_radius, b.wheel_separation, b.max_wheel_speed})
    c.NonNegative(v, path + ".wheel_radius, wheel_separation, max_wheel_speed");
  if (!b.footprint.empty()) CheckFootprint(c, b, path);
}

// Base j: its parameters, footprint, and a start on the floor, clear and apart from the others.
void CheckBase(Checker& c, const Scenario& s, int j, std::set<std::string>& names) {
  const Robot& r = s.robot;
  const Environment& env = s.environment;
  const BaseSpec& b = r.bases[j];
  const std::string path = "robot.bases[" + std::to_string(j) + "]";
  CheckName(c, b.name, path + ".name");
  c.Require(names.insert(b.name).second, path + ".name", "duplicate base name '" + b.name + "'");
  if (b.fixed) {
    CheckFixedBase(c, b, path);
    return;
  }
  if (b.cables.empty()) c.Positive(b.exit_height, path + ".exit_height");
  c.NonNegative(b.radius, path + ".radius");
  c.InRange(b.mass, kMinMass, kMaxMass, path + ".mass");
  c.Positive(b.wheel_radius, path + ".wheel_radius");
  c.Positive(b.wheel_separation, path + ".wheel_separation");
  c.Positive(b.max_wheel_speed, path + ".max_wheel_speed");
  c.Positive(b.max_wheel_acceleration, path + ".max_wheel_acceleration");
  c.Positive(b.wheel_friction, path + ".wheel_friction");
  c.Finite(b.start_heading, path + ".start_heading");
  c.Positive(b.drum_radius, path + ".drum_radius");
  c.AtMost(b.start, kMaxLength, path + ".start");
  c.AtMost(Eigen::Vector3d(b.exit_height, b.radius, b.wheel_radius).cwiseAbs().maxCoeff(),
           kMaxLength, path + ".exit_height, radius, wheel_radius");
  c.AtMost(b.wheel_separation, kMaxLength, path + ".wheel_separation");
  c.AtMost(b.drum_radius, kMaxLength, path + ".drum_radius");
  c.AtMost(b.cog, kMaxLength, path + ".cog");
  c.AtMost(b.max_wheel_speed, kMaxWheelSpeed, path + ".max_wheel_speed");
  c.AtMost(b.max_wheel_acceleration, kMaxWheelAcceleration, path + ".max_wheel_acceleration");
  c.AtMost(b.wheel_friction, kMaxFriction, path + ".wheel_friction");
  c.AtMost(b.start_heading, kMaxAngle, path + ".start_heading");
  CheckFootprint(c, b, path);
  const bool on_floor = (b.start.array() >= env.floor_min.array()).all() &&
                        (b.start.array() <= env.floor_max.array()).all();
  c.Require(on_floor, path + ".start", "is outside environment.floor");
  int nearest = -1;
  const double clearance = InflatedClearance(b.start, Inflation(b, env), env, &nearest);
  c.Require(clearance >= 0, path + ".start",
            "lies inside the inflated " + ObstacleName(env, nearest) + " (clearance " +
                Fmt(clearance) + " m)");
  for (int h = 0; h < j; ++h) {
    if (r.bases[h].fixed) continue;  // min_base_distance is between mobile bases
    const double d = (b.start - r.bases[h].start).norm();
    c.Require(d >= r.min_base_distance, path + ".start",
              "is " + Fmt(d) + " m from base " + r.bases[h].name + ", below min_base_distance " +
                  Fmt(r.min_base_distance));
  }
}

// The keys of FORMAT.md's "General robots": cables, the rigid platform, orientations, the moment
// disturbance and the orientation bounds, and what a point-mass platform may not have.
void CheckGeneralRobot(Checker& c, const Scenario& s) {
  const Robot& r = s.robot;
  const bool rigid = r.RigidPlatform();
  const int dof = rigid ? 6 : 3;
  if (r.General()) {
    int cables = 0;
    std::set<std::string> names;
    for (int j = 0; j < r.num_bases(); ++j) {
      const std::string path = "robot.bases[" + std::to_string(j) + "].cables";
      for (std::size_t k = 0; k < r.bases[j].cables.size(); ++k) {
        const CableSpec& cable = r.bases[j].cables[k];
        const std::string at = path + "[" + std::to_string(k) + "]";
        CheckName(c, cable.name, at + ".name");
        c.Require(names.insert(cable.name).second, at + ".name",
                  "duplicate cable name '" + cable.name + "'");
        c.AtMost(cable.exit, kMaxLength, at + ".exit");
        c.NonNegative(cable.exit.z(), at + ".exit");
        c.AtMost(cable.attachment, kMaxLength, at + ".attachment");
      }
      cables += static_cast<int>(CablesOf(r.bases[j]).size());
    }
    c.Require(cables > dof, "robot.bases",
              std::to_string(cables) + " cables cannot hold a platform of " + std::to_string(dof) +
                  " degrees of freedom with positive tensions: at least " +
                  std::to_string(dof + 1));
    c.Require(cables <= kMaxCables, "robot.bases",
              "at most " + std::to_string(kMaxCables) + " cables are supported (got " +
                  std::to_string(cables) + ")");
  }
  const Eigen::Vector3d& inertia = r.platform_inertia;
  if (!inertia.isZero()) {
    const bool positive = (inertia.array() > 0).all();
    const bool triangle = inertia[0] <= inertia[1] + inertia[2] &&
                          inertia[1] <= inertia[0] + inertia[2] &&
                          inertia[2] <= inertia[0] + inertia[1];
    c.Require(positive && triangle, "robot.platform.inertia",
              "each moment must be > 0 and at most the sum of the other two");
    c.AtMost(inertia, kMaxMass * kMaxLength * kMaxLength, "robot.platform.inertia");
  }
  if (!r.platform_size.isZero()) {
    c.Require((r.platform_size.array() > 0).all(), "robot.platform.size",
              "must be > 0 on every axis");
    c.AtMost(r.platform_size, kMaxLength, "robot.platform.size");
  }
  const Task& t = s.task;
  const PlannerSettings& pl = s.planner;
  if (!rigid) {
    // A point mass has no orientation, no moment capacity and no orientation bounds.
    const char* why =
        "needs a rigid platform (robot.platform.inertia or an attachment off its origin)";
    c.Require(t.start_orientation.isZero(), "task.start_orientation", why);
    for (std::size_t i = 0; i < t.waypoints.size(); ++i)
      c.Require(t.waypoints[i].orientation.isZero(),
                "task.waypoints[" + std::to_string(i) + "].orientation", why);
    c.Require(!t.moment_disturbance, "task.required_wrench.disturbance",
              std::string("six numbers ") + why);
    c.Require(!pl.max_tilt, "planner.max_tilt", why);
    c.Require(!pl.max_angular_speed, "planner.max_angular_speed", why);
    return;
  }
  const double tilt = pl.max_tilt.value_or(kDefaultMaxTilt);
  c.Require(tilt > 0 && tilt < M_PI / 2, "planner.max_tilt",
            "must be in (0, pi/2) (got " + Fmt(tilt) + ")");
  const double rate = pl.max_angular_speed.value_or(kDefaultMaxAngularSpeed);
  c.Positive(rate, "planner.max_angular_speed");
  c.AtMost(rate, kMaxWheelSpeed, "planner.max_angular_speed");
  if (t.moment_disturbance) {
    c.Require((t.moment_disturbance->array() >= 0).all(), "task.required_wrench.disturbance",
              "must be >= 0 on every axis");
    c.AtMost(*t.moment_disturbance, kMaxTension * kMaxLength, "task.required_wrench.disturbance");
  }
  const auto orientation = [&](const Eigen::Vector3d& rpy, const std::string& path) {
    c.AtMost(rpy, kMaxAngle, path);
    c.Require(std::abs(rpy[0]) <= tilt && std::abs(rpy[1]) <= tilt, path,
              "roll and pitch must be within planner.max_tilt " + Fmt(tilt) + " rad");
  };
  orientation(t.start_orientation, "task.start_orientation");
  for (std::size_t i = 0; i < t.waypoints.size(); ++i)
    orientation(t.waypoints[i].orientation,
                "task.waypoints[" + std::to_string(i) + "].orientation");
}

void CheckBases(Checker& c, const Scenario& s) {
  const int p = s.robot.num_bases();
  c.Require(p >= 3 || s.robot.General(), "robot.bases",
            "needs at least 3 bases to hold a point-mass platform (got " + std::to_string(p) + ")");
  c.Require(p >= 1, "robot.bases", "needs at least one base");
  c.Require(p <= kMaxBases, "robot.bases",
            "at most " + std::to_string(kMaxBases) + " bases are supported (got " +
                std::to_string(p) + ")");
  std::set<std::string> names;
  for (int j = 0; j < p; ++j) CheckBase(c, s, j, names);
  CheckGeneralRobot(c, s);
}

// Table and obstacle names are one namespace, the moving obstacles' included.
class FurnitureNames {
 public:
  explicit FurnitureNames(Checker& c) : c_(c) {}
  void Add(const std::string& name, const std::string& path) {
    CheckName(c_, name, path + ".name");
    c_.Require(names_.insert(name).second, path + ".name",
               "duplicate table or obstacle name '" + name + "'");
  }

 private:
  Checker& c_;
  std::set<std::string> names_;
};

// The floor, the safety margin, the tables and the obstacles.
void CheckFurniture(Checker& c, const Environment& env, FurnitureNames& unique_name) {
  c.Require((env.floor_max.array() > env.floor_min.array()).all(), "environment.floor",
            "each axis needs min < max");
  c.AtMost(env.floor_min, kMaxLength, "environment.floor.min");
  c.AtMost(env.floor_max, kMaxLength, "environment.floor.max");
  c.NonNegative(env.safety_margin, "environment.safety_margin");
  c.AtMost(env.safety_margin, kMaxLength, "environment.safety_margin");
  const std::size_t furniture = env.tables.size() + env.obstacles.size();
  c.Require(furniture <= kMaxFurniture, "environment",
            std::to_string(furniture) + " tables and obstacles, above the limit of " +
                std::to_string(kMaxFurniture));
  for (int i = 0; i < static_cast<int>(env.tables.size()); ++i) {
    const std::string path = "environment.tables[" + std::to_string(i) + "]";
    c.Require((env.tables[i].size.array() > 0).all(), path + ".size", "must be > 0 on both axes");
    c.Positive(env.tables[i].height, path + ".height");
    c.AtMost(env.tables[i].center, kMaxLength, path + ".center");
    c.AtMost(env.tables[i].size, kMaxLength, path + ".size");
    c.AtMost(env.tables[i].height, kMaxLength, path + ".height");
    unique_name.Add(env.tables[i].name, path);
  }
  for (int i = 0; i < static_cast<int>(env.obstacles.size()); ++i) {
    const std::string path = "environment.obstacles[" + std::to_string(i) + "]";
    c.Positive(env.obstacles[i].radius, path + ".radius");
    c.Positive(env.obstacles[i].height, path + ".height");
    c.AtMost(env.obstacles[i].center, kMaxLength, path + ".center");
    c.AtMost(env.obstacles[i].radius, kMaxLength, path + ".radius");
    c.AtMost(env.obstacles[i].height, kMaxLength, path + ".height");
    unique_name.Add(env.obstacles[i].name, path);
  }
}

void CheckMovingObstacles(Checker& c, const Environment& env, FurnitureNames& unique_name) {
  c.Require(env.moving_obstacles.size() <= kMaxMovingObstacles, "environment.moving_obstacles",
            std::to_string(env.moving_obstacles.size()) + " moving obstacles, above the limit of " +
                std::to_string(kMaxMovingObstacles));
  for (int i = 0; i < static_cast<int>(env.moving_obstacles.size()); ++i) {
    const MovingObstacle& o = env.moving_obstacles[i];
    const std::string path = "environment.moving_obstacles[" + std::to_string(i) + "]";
    c.Positive(o.radius, path + ".radius");
    c.Positive(o.height, path + ".height");
    c.AtMost(o.radius, kMaxLength, path + ".radius");
    c.AtMost(o.height, kMaxLength, path + ".height");
    unique_name.Add(o.name, path);
    c.Require(!o.path.empty() && o.path.size() <= kMaxObstaclePathPoints, path + ".path",
              "needs 1.." + std::to_string(kMaxObstaclePathPoints) + " points (got " +
                  std::to_string(o.path.size()) + ")");
    for (std::size_t k = 0; k < o.path.size(); ++k) {
      const std::string at = path + ".path[" + std::to_string(k) + "]";
      c.InRange(o.path[k].t, -kMaxDuration, kMaxDuration, at + ".t");
      c.AtMost(o.path[k].position, kMaxLength, at);
      if (k > 0) {
        c.Require(o.path[k].t > o.path[k - 1].t, at + ".t",
                  "times must increase (" + Fmt(o.path[k].t) + " s after " + Fmt(o.path[k - 1].t) +
                      " s)");
      }
    }
  }
}

// The grid, the start, the waypoints and the disturbance.
void CheckTask(Checker& c, const Scenario& s) {
  const Environment& env = s.environment;
  const Task& t = s.task;
  const PlannerSettings& pl = s.planner;
  c.InRange(t.dt, kMinStep, kMaxDuration, "task.dt");
  c.Require(
      t.steps >= 2 && t.steps <= kMaxSteps, "task.steps",
      "must be in 2.." + std::to_string(kMaxSteps) + " (got " + std::to_string(t.steps) + ")");
  c.Require((t.steps - 1) * t.dt <= kMaxDuration, "task.dt",
            "N - 1 = " + std::to_string(t.steps - 1) + " steps of " + Fmt(t.dt) + " s make " +
                Fmt((t.steps - 1) * t.dt) + " s, above the limit of " + Fmt(kMaxDuration) + " s");
  c.AtMost(t.start, kMaxLength, "task.start");
  c.AtMost(t.disturbance, kMaxTension, "task.required_wrench.disturbance");
  auto in_floor = [&](const Eigen::Vector3d& q) {
    return (q.head<2>().array() >= env.floor_min.array()).all() &&
           (q.head<2>().array() <= env.floor_max.array()).all();
  };
  c.Require(in_floor(t.start), "task.start", "platform (x, y) is outside environment.floor");
  int previous = 1;
  std::set<std::string> waypoint_names;
  for (int i = 0; i < static_cast<int>(t.waypoints.size()); ++i) {
    const Waypoint& w = t.waypoints[i];
    const std::string path = "task.waypoints[" + std::to_string(i) + "]";
    CheckName(c, w.name, path + ".name");
    c.Require(waypoint_names.insert(w.name).second, path + ".name",
              "duplicate waypoint name '" + w.name + "'");
    c.Require(
        w.step >= 2 && w.step <= t.steps, path + ".step",
        "must be in 2..N = " + std::to_string(t.steps) + " (got " + std::to_string(w.step) + ")");
    c.Require(w.step > previous, path + ".step",
              "must come after the previous waypoint's step " + std::to_string(previous));
    previous = std::max(previous, w.step);
    c.Require(in_floor(w.position), path + ".position",
              "platform (x, y) is outside environment.floor");
    c.Require(w.position.z() >= pl.platform_z_min && w.position.z() <= pl.platform_z_max,
              path + ".position", "z = " + Fmt(w.position.z()) + " is outside planner.platform_z");
  }
  c.Require((t.disturbance.array() >= 0).all(), "task.required_wrench.disturbance",
            "must be >= 0 on every axis");
}

void CheckPlannerSettings(Checker& c, const Scenario& s) {
  const Task& t = s.task;
  const PlannerSettings& pl = s.planner;
  c.NonNegative(pl.weight_capacity_margin, "planner.weights.capacity_margin");
  c.NonNegative(pl.weight_base_motion, "planner.weights.base_motion");
  c.AtMost(pl.weight_capacity_margin, kMaxWeight, "planner.weights.capacity_margin");
  c.AtMost(pl.weight_base_motion, kMaxWeight, "planner.weights.base_motion");
  c.Positive(pl.max_speed_platform, "planner.max_speed.platform");
  c.Positive(pl.max_speed_base, "planner.max_speed.base");
  c.AtMost(pl.max_speed_platform, kMaxSpeed, "planner.max_speed.platform");
  c.AtMost(pl.max_speed_base, kMaxSpeed, "planner.max_speed.base");
  c.AtMost(pl.platform_z_min, kMaxLength, "planner.platform_z.min");
  c.AtMost(pl.platform_z_max, kMaxLength, "planner.platform_z.max");
  c.Require(pl.platform_z_max > pl.platform_z_min, "planner.platform_z", "needs min < max");
  c.Require(t.start.z() >= pl.platform_z_min && t.start.z() <= pl.platform_z_max, "task.start",
            "z = " + Fmt(t.start.z()) + " is outside planner.platform_z");
}

}  // namespace

std::vector<ValidationIssue> ValidateScenario(const Scenario& s) {
  Checker c;
  CheckRobot(c, s.robot);
  CheckBases(c, s);
  FurnitureNames furniture(c);
  CheckFurniture(c, s.environment, furniture);
  CheckMovingObstacles(c, s.environment, furniture);
  CheckTask(c, s);
  CheckPlannerSettings(c, s);
  return c.issues;
}

std::string ConfigurationProblem(const Eigen::VectorXd& x) {
  for (Eigen::Index c = 0; c < x.size(); ++c) {
    const int base = Config::BaseOfComponent(static_cast<int>(c));
    const bool heading = Config::IsHeading(static_cast<int>(c));
    const std::string name = base < 0 ? std::string("p") + "xyz"[c]
                                      : "b" + std::to_string(base + 1) +
                                            (heading                      ? " heading"
                                             : c == Config::Base(base, 0) ? "x"
                                                                          : "y");
    const double limit = heading ? kMaxAngle : kMaxLength;
    if (!std::isfinite(x[c])) return name + ": " + Fmt(x[c]) + " is not a finite number";
    if (std::abs(x[c]) > limit) {
      return name + ": " + Fmt(x[c]) + " is beyond the limit of " + Fmt(limit) +
             (heading ? " rad" : " m");
    }
  }
  return {};
}

}  // namespace mcdpr
