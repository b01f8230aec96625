// SPDX-License-Identifier: BSD-3-Clause
// Plain model types of an MCDPR scenario (robot, environment, task, planner settings).
// SI units throughout; frame F0 has z up and the floor at z = 0 (see examples/FORMAT.md).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mcdpr {

// How the tipping conditions (Eq. 5-6) treat the unknown heading of a base.
enum class TippingHeading {
  kFixed,      // base frame axes parallel to F0 (the paper's state has no heading)
  kWorstCase,  // the condition must hold for every heading of the base
};

// One mobile base M_j carrying cable C_j; its exit point A_j is on the base z axis.
// A cable of a general robot (examples/FORMAT.md, "General robots"): where it leaves its base and
// where it holds the platform.
struct CableSpec {
  std::string name;                                // unique among every base's cables
  Eigen::Vector3d exit = Eigen::Vector3d::Zero();  // A in the base frame, z above the floor, m
  Eigen::Vector3d attachment = Eigen::Vector3d::Zero();  // B in the platform frame, m
};

struct BaseSpec {
  std::string name;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // initial (x, y) of O_bj in F0, m
  double exit_height = 0;                           // height of A_j above the floor, m
  double radius = 0;                                // collision radius, m
  double mass = 0;                                  // whole base, kg
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();    // centre of gravity in the base frame, m
  std::vector<Eigen::Vector2d> footprint;  // wheel contacts C_oj, base frame, counter-clockwise
  double wheel_radius = 0;                 // m
  double wheel_separation = 0;             // m
  double max_wheel_speed = 0;              // rad/s
  double max_wheel_acceleration = 0;       // rad/s^2 (the loader's default: max_wheel_speed / 1 s)
  double wheel_friction = 0.8;             // Coulomb coefficient of a drive wheel on the floor
  double start_heading = 0;                // rad, from F0's x axis to the base's driving direction
  double drum_radius = 0.1;                // winch drum radius, m
  // General robots: the cables the base carries (empty: one cable, exit (0, 0, exit_height),
  // attachment at the platform's origin, as in the paper), and a base that never moves and
  // cannot tip (a post of a classic CDPR).
  std::vector<CableSpec> cables;
  bool fixed = false;
};

struct CableLimits {
  double tension_min = 0;  // N, Eq. (4)
  double tension_max = 0;  // N
  double length_min = 0;   // m, Eq. (16)
  double length_max = 0;   // m
};

struct Robot {
  double gravity = 9.81;     // m/s^2 along -z
  double platform_mass = 0;  // kg
  CableLimits cables;
  std::vector<BaseSpec> bases;
  double min_base_distance = 0;  // d_min of Eq. (17), m
  TippingHeading tipping_heading = TippingHeading::kFixed;
  // A rigid platform (examples/FORMAT.md): principal moments of inertia about the centre of mass,
  // kg m^2, and the box drawn for it, m; zero when not given.
  Eigen::Vector3d platform_inertia = Eigen::Vector3d::Zero();
  Eigen::Vector3d platform_size = Eigen::Vector3d::Zero();

  int num_bases() const { return static_cast<int>(bases.size()); }
  // The platform has 6 DoF: its inertia is given or a cable holds it off its origin.
  bool RigidPlatform() const;
  // Any key of FORMAT.md's "General robots" in use: a rigid platform, a base with its own cable
  // list, or a fixed base. The paper's robots (MoPICK) are not general.
  bool General() const;
};

// The cables base j carries, its default single cable included.
std::vector<CableSpec> CablesOf(const BaseSpec& base);

// The first key that makes the robot general (Robot::General), e.g. "robot.bases[0].cables";
// empty for the paper's robots.
std::string GeneralKey(const Robot& robot);

// What this version cannot do yet with a general robot: it reads and validates it, but its
// wrench model, planners and simulation are the paper's (a point-mass platform, one cable per
// mobile base). Thrown where a computation would need the general model.
class UnsupportedRobot : public std::invalid_argument {
 public:
  explicit UnsupportedRobot(const Robot& robot);
  explicit UnsupportedRobot(const std::string& what) : std::invalid_argument(what) {}
};

struct Table {
  std::string name;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // m
  Eigen::Vector2d size = Eigen::Vector2d::Zero();    // full extent along x and y, m
  double height = 0;                                 // m
};

struct Obstacle {
  std::string name;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // m
  double radius = 0;                                 // m
  double height = 0;                                 // m
};

// A person, cart or robot crossing the floor: a vertical cylinder whose centre follows a
// piecewise-linear path of (t, x, y) points, held at its first point before it and at its last
// after it (geometry.h: CenterAt).
struct ObstacleWaypoint {
  double t = 0;                                        // s from the task's start
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // centre, F0, m
};

struct MovingObstacle {
  std::string name;
  double radius = 0;                   // m
  double height = 0;                   // m
  std::vector<ObstacleWaypoint> path;  // t strictly increasing, at least one point
};

struct Environment {
  Eigen::Vector2d floor_min = Eigen::Vector2d::Zero();  // m
  Eigen::Vector2d floor_max = Eigen::Vector2d::Zero();  // m
  double safety_margin = 0;                             // m, added to every inflation
  std::vector<Table> tables;
  std::vector<Obstacle> obstacles;
  std::vector<MovingObstacle> moving_obstacles;
};

struct Waypoint {
  std::string name;
  int step = 0;  // 1-based node index
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();  // roll, pitch, yaw, rad (rigid only)
};

struct Task {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();        // platform position p_1, m
  double dt = 0;                                          // Euler step, s
  int steps = 0;                                          // number of nodes N
  std::vector<Waypoint> waypoints;                        // sorted by step
  Eigen::Vector3d disturbance = Eigen::Vector3d::Zero();  // RWS half-widths per axis, N
  // A rigid platform's: its orientation at node 1 (roll, pitch, yaw, R = Rz Ry Rx), rad, and the
  // RWS half-widths of the moments, N m (given only by a six-number disturbance).
  Eigen::Vector3d start_orientation = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> moment_disturbance;
};

struct PlannerSettings {
  double weight_capacity_margin = 0.4;  // k1 of Eq. (13)
  double weight_base_motion = 0.6;      // k2 of Eq. (13)
  double max_speed_platform = 0;        // m/s, per axis
  double max_speed_base = 0;            // m/s, per axis
  double platform_z_min = 0;            // m
  double platform_z_max = 0;            // m
  // A rigid platform's bounds on abs(roll) and abs(pitch), rad, and on each Euler-angle rate,
  // rad/s (FORMAT.md's defaults when not given).
  std::optional<double> max_tilt, max_angular_speed;
};

struct Scenario {
  std::string name;
  Robot robot;
  Environment environment;
  Task task;
  PlannerSettings planner;
};

}  // namespace mcdpr
