// SPDX-License-Identifier: BSD-3-Clause
// The MuJoCo model (MJCF text) of a scenario: floor, tables and obstacles, every mobile base with
// its wheels, casters, mast and cable exit point, the point-mass platform and the cables.
//
// Frames follow the paper: F0 with z up and the floor at z = 0; each base body's frame is its
// reference point O_bj on the floor, x forward (the wheels' rolling direction), z up.
//  - A base is a free body of the scenario's mass and centre of gravity (the wheels included):
//    two motorized wheels (hinge joints about the base y axis at +-wheel_separation/2, velocity
//    actuators in rad/s), frictionless casters at the footprint's contact points (the support
//    polygon of the tipping model), a collision cylinder of the base's radius clear of the floor,
//    a mast up to exit_height and the site A_j on top.
//  - The platform is a free sphere of the platform's mass that touches nothing.
//  - Cable j is a spatial tendon from A_j to the platform, driven by a winch: a motor on the
//    tendon whose force is limited to [-tension_max, 0] (it can only pull).
#pragma once

#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"

namespace mcdpr::sim {

struct MjcfOptions {
  double timestep = 0.002;       // s
  double caster_radius = 0.02;   // m
  double wheel_mass = 0.1;       // kg each, part of the base's mass
  double wheel_width = 0.02;     // m
  double wheel_armature = 0.01;  // kg m^2, the gear motor's reflected inertia
  double wheel_gain = 10.0;      // N m s / rad of the velocity actuators (a stiff motor servo)
  double wheel_torque = 6.0;     // N m, actuator torque limit
  // Friction as stiff as the contacts' normal constraint: MuJoCo's soft friction (pyramidal
  // cones, impratio 1) lets a loaded wheel creep well below its friction limit, and the bases
  // then drift off their paths at a quarter of their wheel_friction. Elliptic cones with a
  // frictional impedance `impratio` times the normal one are MuJoCo's remedy for such slip.
  double impratio = 10.0;
  // The casters sit this far (m) above the floor when the chassis is level, so that a base
  // stands on its drive wheels and a caster takes load only once the chassis pitches toward it
  // (by clearance / its distance from the axle, under 1e-2 rad). A rigid chassis on two wheels
  // and its casters rests on whichever contacts the solver favours: it put 4-10 N of a 88 N base
  // on its wheels, and 0 N on one of them in a turn, which then spun in place.
  double caster_clearance = 5e-4;
  double chassis_clearance = 0.05;  // m from the floor to the bottom of the collision cylinder
  double chassis_height = 0.3;      // m
  double platform_radius = 0.03;    // m, drawn only
};

// Names of the model's elements (MJCF names), by base or cable index.
struct MjcfNames {
  static std::string Base(const BaseSpec& b) { return "base_" + b.name; }
  static std::string Chassis(const BaseSpec& b) { return "base_" + b.name + "_chassis"; }
  static std::string Caster(const BaseSpec& b, int k) {
    return "base_" + b.name + "_caster" + std::to_string(k + 1);
  }
  static std::string Wheel(const BaseSpec& b, bool left) {
    return "base_" + b.name + (left ? "_wheel_left" : "_wheel_right");
  }
  static std::string Exit(int j) { return "exit_" + std::to_string(j + 1); }
  static std::string Cable(int j) { return "cable_" + std::to_string(j + 1); }
  static std::string Winch(int j) { return "winch_" + std::to_string(j + 1); }
  static std::string Table(const Table& t) { return "table_" + t.name; }
  static std::string Obstacle(const Obstacle& o) { return "obstacle_" + o.name; }
  // A moving obstacle: a mocap body (moved by the simulator along its path) and its geom.
  static std::string Moving(const MovingObstacle& o) { return "moving_" + o.name; }
};

// MJCF of the scenario with the robot at configuration x (model/configuration.h: the bases at
// its positions and headings). Throws std::invalid_argument on a size that does not match the
// scenario.
std::string BuildMjcf(const Scenario& scenario, const Eigen::VectorXd& x,
                      const MjcfOptions& options = {});

}  // namespace mcdpr::sim
