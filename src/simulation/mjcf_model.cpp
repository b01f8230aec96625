// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/simulation/mjcf_model.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "mcdpr/model/configuration.h"
#include "mcdpr/model/geometry.h"

namespace mcdpr::sim {
namespace {

// Numbers with enough digits that the model is the scenario's, not a rounding of it.
class Xml {
 public:
  Xml() { s_ << std::setprecision(12); }
  template <class T>
  Xml& operator<<(const T& v) {
    s_ << v;
    return *this;
  }
  Xml& V(double a, double b) {
    s_ << a << " " << b;
    return *this;
  }
  Xml& V(double a, double b, double c) {
    s_ << a << " " << b << " " << c;
    return *this;
  }
  std::string str() const { return s_.str(); }

 private:
  std::ostringstream s_;
};

void Base(Xml& xml, const Robot& robot, int j, const Eigen::Vector2d& at, double heading,
          const MjcfOptions& o) {
  const BaseSpec& b = robot.bases[j];
  const double half = 0.5 * b.wheel_separation, r = b.wheel_radius;
  // The chassis carries the mass the wheels do not, placed so that the whole base has its cog.
  const double chassis_mass = b.mass - 2 * o.wheel_mass;
  if (chassis_mass <= 0) {
    throw std::invalid_argument("base " + b.name + ": mass " + std::to_string(b.mass) +
                                " kg is not more than its two wheels");
  }
  const Eigen::Vector3d wheels_moment = o.wheel_mass * Eigen::Vector3d(0, 0, 2 * r);
  const Eigen::Vector3d cog = (b.mass * b.cog - wheels_moment) / chassis_mass;
  // Inertia of a uniform box of the footprint's extent and twice the cog height: only the mass
  // and the cog enter the statics that the tipping model describes.
  Eigen::Vector2d lo = b.footprint.front(), hi = lo;
  for (const Eigen::Vector2d& c : b.footprint) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const Eigen::Vector3d extent((hi - lo).x(), (hi - lo).y(), std::max(2 * b.cog.z(), 0.05));
  const Eigen::Vector3d inertia =
      chassis_mass / 12 *
      Eigen::Vector3d(extent.y() * extent.y() + extent.z() * extent.z(),
                      extent.x() * extent.x() + extent.z() * extent.z(),
                      extent.x() * extent.x() + extent.y() * extent.y());
  const std::string name = MjcfNames::Base(b);
  xml << "    <body name=\"" << name << "\" pos=\"";
  xml.V(at.x(), at.y(), 0) << "\" euler=\"0 0 " << heading << "\">\n";
  xml << "      <freejoint name=\"" << name << "_free\"/>\n";
  xml << "      <inertial pos=\"";
  xml.V(cog.x(), cog.y(), cog.z()) << "\" mass=\"" << chassis_mass << "\" diaginertia=\"";
  xml.V(inertia.x(), inertia.y(), inertia.z()) << "\"/>\n";
  xml << "      <geom name=\"" << MjcfNames::Chassis(b) << "\" class=\"chassis\" size=\""
      << b.radius << " " << 0.5 * o.chassis_height << "\" pos=\"0 0 "
      << o.chassis_clearance + 0.5 * o.chassis_height << "\"/>\n";
  xml << "      <geom name=\"" << name << "_mast\" class=\"visual\" type=\"capsule\" size=\"0.02\" "
      << "fromto=\"0 0 " << o.chassis_clearance + o.chassis_height << " 0 0 " << b.exit_height
      << "\"/>\n";
  xml << "      <site name=\"" << MjcfNames::Exit(j) << "\" pos=\"0 0 " << b.exit_height
      << "\" size=\"0.03\"/>\n";
  for (std::size_t k = 0; k < b.footprint.size(); ++k) {
    xml << "      <geom name=\"" << MjcfNames::Caster(b, static_cast<int>(k))
        << "\" class=\"caster\" size=\"" << o.caster_radius << "\" pos=\"";
    xml.V(b.footprint[k].x(), b.footprint[k].y(), o.caster_radius + o.caster_clearance) << "\"/>\n";
  }
  for (const bool left : {true, false}) {
    const std::string wheel = MjcfNames::Wheel(b, left);
    xml << "      <body name=\"" << wheel << "\" pos=\"0 " << (left ? half : -half) << " " << r
        << "\">\n";
    xml << "        <joint name=\"" << wheel << "\" type=\"hinge\" axis=\"0 1 0\" armature=\""
        << o.wheel_armature << "\"/>\n";
    // The floor touches a sphere of the wheel's radius: one contact point under the axle, as
    // under a tyre's crown. A cylinder's flat rim meets the floor at its two edges, and the
    // contact jumps between them at tilts of 1e-3 rad, which yaws the base.
    xml << "        <geom name=\"" << wheel << "\" class=\"wheel\" size=\"" << r << "\" mass=\""
        << o.wheel_mass << "\" friction=\"" << b.wheel_friction << " 0.005 0.0001\"/>\n";
    xml << "        <geom class=\"visual\" type=\"cylinder\" euler=\"1.5707963267949 0 0\" size=\""
        << r << " " << 0.5 * o.wheel_width << "\" rgba=\"0.1 0.1 0.1 1\"/>\n";
    xml << "      </body>\n";
  }
  xml << "    </body>\n";
}

}  // namespace

std::string BuildMjcf(const Scenario& s, const Eigen::VectorXd& x, const MjcfOptions& o) {
  const Robot& robot = s.robot;
  const int p = robot.num_bases();
  if (x.size() != Config::Size(p)) {
    throw std::invalid_argument("BuildMjcf: configuration of size " + std::to_string(x.size()) +
                                " for " + std::to_string(p) + " bases");
  }
  const Environment& env = s.environment;
  Xml xml;
  xml << "<mujoco model=\"mcdpr_" << s.name << "\">\n";
  xml << "  <compiler angle=\"radian\" inertiafromgeom=\"auto\"/>\n";
  xml << "  <option timestep=\"" << o.timestep << "\" gravity=\"0 0 " << -robot.gravity
      << "\" integrator=\"implicit\" cone=\"elliptic\" impratio=\"" << o.impratio << "\"/>\n";
  xml << "  <visual><global offwidth=\"1280\" offheight=\"720\"/></visual>\n";
  xml << "  <default>\n";
  // Contacts: the floor (1) touches wheels and casters; furniture (2) touches chassis; chassis
  // (2) also touch each other; the platform and the masts touch nothing.
  xml << "    <default class=\"chassis\"><geom type=\"cylinder\" contype=\"2\" conaffinity=\"2\" "
         "mass=\"0\" rgba=\"0.3 0.3 0.35 0.6\"/></default>\n";
  xml << "    <default class=\"caster\"><geom type=\"sphere\" contype=\"1\" conaffinity=\"0\" "
         "condim=\"1\" priority=\"1\" friction=\"0 0 0\" mass=\"0\" rgba=\"0.8 0.8 0.8 1\"/>"
         "</default>\n";
  xml << "    <default class=\"wheel\"><geom type=\"sphere\" contype=\"1\" conaffinity=\"0\" "
         "condim=\"3\" rgba=\"0.1 0.1 0.1 0\"/></default>\n";
  xml << "    <default class=\"visual\"><geom contype=\"0\" conaffinity=\"0\" mass=\"0\" "
         "rgba=\"0.6 0.6 0.6 1\"/></default>\n";
  xml << "    <default class=\"furniture\"><geom contype=\"2\" conaffinity=\"2\" "
         "rgba=\"0.7 0.5 0.3 1\"/></default>\n";
  xml << "  </default>\n";
  xml << "  <worldbody>\n";
  xml << "    <light pos=\"";
  xml.V(0.5 * (env.floor_min.x() + env.floor_max.x()),
        0.5 * (env.floor_min.y() + env.floor_max.y()), 5)
      << "\" dir=\"0 0 -1\"/>\n";
  const Eigen::Vector2d centre = 0.5 * (env.floor_min + env.floor_max);
  const Eigen::Vector2d half = 0.5 * (env.floor_max - env.floor_min);
  xml << "    <geom name=\"floor\" type=\"plane\" contype=\"0\" conaffinity=\"1\" pos=\"";
  xml.V(centre.x(), centre.y(), 0) << "\" size=\"";
  xml.V(half.x() + 2, half.y() + 2, 0.1) << "\" rgba=\"0.9 0.9 0.9 1\"/>\n";
  for (const Table& t : env.tables) {
    xml << "    <geom name=\"" << MjcfNames::Table(t)
        << "\" class=\"furniture\" type=\"box\" pos=\"";
    xml.V(t.center.x(), t.center.y(), 0.5 * t.height) << "\" size=\"";
    xml.V(0.5 * t.size.x(), 0.5 * t.size.y(), 0.5 * t.height) << "\"/>\n";
  }
  for (const Obstacle& ob : env.obstacles) {
    xml << "    <geom name=\"" << MjcfNames::Obstacle(ob)
        << "\" class=\"furniture\" type=\"cylinder\" pos=\"";
    xml.V(ob.center.x(), ob.center.y(), 0.5 * ob.height) << "\" size=\"";
    xml.V(ob.radius, 0.5 * ob.height) << "\"/>\n";
  }
  for (const MovingObstacle& ob : env.moving_obstacles) {
    const Eigen::Vector2d c = CenterAt(ob, 0.0);
    xml << "    <body name=\"" << MjcfNames::Moving(ob) << "\" mocap=\"true\" pos=\"";
    xml.V(c.x(), c.y(), 0.5 * ob.height) << "\">\n";
    xml << "      <geom name=\"" << MjcfNames::Moving(ob)
        << "\" class=\"furniture\" type=\"cylinder\" rgba=\"0.75 0.22 0.17 1\" size=\"";
    xml.V(ob.radius, 0.5 * ob.height) << "\"/>\n";
    xml << "    </body>\n";
  }
  for (int j = 0; j < p; ++j) {
    Base(xml, robot, j, Config::BaseOf(x, j), x[Config::Heading(j)], o);
  }
  xml << "    <body name=\"platform\" pos=\"";
  xml.V(x[0], x[1], x[2]) << "\">\n";
  xml << "      <freejoint name=\"platform_free\"/>\n";
  xml << "      <geom name=\"platform\" type=\"sphere\" size=\"" << o.platform_radius
      << "\" mass=\"" << robot.platform_mass
      << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.9 0.2 0.2 1\"/>\n";
  xml << "      <site name=\"platform_anchor\" size=\"0.01\"/>\n";
  xml << "    </body>\n";
  xml << "  </worldbody>\n";
  xml << "  <tendon>\n";
  for (int j = 0; j < p; ++j) {
    xml << "    <spatial name=\"" << MjcfNames::Cable(j) << "\" width=\"0.004\">"
        << "<site site=\"" << MjcfNames::Exit(j) << "\"/><site site=\"platform_anchor\"/>"
        << "</spatial>\n";
  }
  xml << "  </tendon>\n";
  xml << "  <actuator>\n";
  const double tmax = robot.cables.tension_max;
  for (int j = 0; j < p; ++j) {
    xml << "    <motor name=\"" << MjcfNames::Winch(j) << "\" tendon=\"" << MjcfNames::Cable(j)
        << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"" << -tmax << " 0\" "
        << "forcelimited=\"true\" forcerange=\"" << -tmax << " 0\"/>\n";
  }
  for (int j = 0; j < p; ++j) {
    for (const bool left : {true, false}) {
      const std::string wheel = MjcfNames::Wheel(robot.bases[j], left);
      xml << "    <velocity name=\"" << wheel << "\" joint=\"" << wheel << "\" kv=\""
          << o.wheel_gain << "\" forcelimited=\"true\" forcerange=\"" << -o.wheel_torque << " "
          << o.wheel_torque << "\"/>\n";
    }
  }
  xml << "  </actuator>\n";
  xml << "</mujoco>\n";
  return xml.str();
}

}  // namespace mcdpr::sim
