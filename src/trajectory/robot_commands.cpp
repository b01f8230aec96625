#include "mcdpr/trajectory/robot_commands.h"

#include <cmath>

namespace mcdpr {
namespace {

constexpr double kStopped = 1e-4;  // m/s: below this a base holds its heading

double WrapToPi(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

std::vector<CommandSample> MakeCommands(const Scenario& s, const WrenchModel& model,
                                        const std::vector<MotionSample>& samples) {
  const int p = s.robot.num_bases();
  std::vector<CommandSample> out(samples.size());
  for (int j = 0; j < p; ++j) {
    const BaseSpec& base = s.robot.bases[j];
    // Heading before the first motion: that motion's direction.
    double heading = 0;
    for (const MotionSample& m : samples) {
      const Eigen::Vector2d v = m.v.segment<2>(3 + 2 * j);
      if (v.norm() > kStopped) {
        heading = std::atan2(v.y(), v.x());
        break;
      }
    }
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const Eigen::Vector2d v = samples[k].v.segment<2>(3 + 2 * j);
      const Eigen::Vector2d a = samples[k].a.segment<2>(3 + 2 * j);
      BaseCommand c;
      const double speed = v.norm();
      if (speed > kStopped) {
        const double forward = std::atan2(v.y(), v.x());
        const double turn_forward = WrapToPi(forward - heading);
        const double turn_backward = WrapToPi(forward + M_PI - heading);
        const bool backward = std::abs(turn_backward) < std::abs(turn_forward);
        heading += backward ? turn_backward : turn_forward;
        c.speed = backward ? -speed : speed;
        // Rate of the tangent's direction, the same whichever way the base drives.
        c.yaw_rate = (v.x() * a.y() - v.y() * a.x()) / (speed * speed);
      }
      c.heading = heading;
      const double half = 0.5 * base.wheel_separation;
      c.wheel_left = (c.speed - c.yaw_rate * half) / base.wheel_radius;
      c.wheel_right = (c.speed + c.yaw_rate * half) / base.wheel_radius;
      c.wheel_limit_exceeded =
          std::max(std::abs(c.wheel_left), std::abs(c.wheel_right)) > base.max_wheel_speed;
      out[k].bases.push_back(c);
    }
  }
  std::vector<double> initial_length(p, 0.0);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const MotionSample& m = samples[k];
    CommandSample& c = out[k];
    c.t = m.t;
    const PoseEvaluation e = model.Evaluate(m.x);
    c.capacity_margin = e.margin.value;
    if (e.tension.feasible) c.tensions = e.tension.tensions;
    for (int j = 0; j < p; ++j) {
      const Eigen::Vector3d d(m.x[3 + 2 * j] - m.x[0], m.x[4 + 2 * j] - m.x[1],
                              s.robot.bases[j].exit_height - m.x[2]);
      const Eigen::Vector3d dv(m.v[3 + 2 * j] - m.v[0], m.v[4 + 2 * j] - m.v[1], -m.v[2]);
      CableCommand cable;
      cable.length = d.norm();
      cable.rate = d.dot(dv) / cable.length;
      if (k == 0) initial_length[j] = cable.length;
      const double r = s.robot.bases[j].drum_radius;
      cable.drum_angle = (initial_length[j] - cable.length) / r;
      cable.drum_speed = -cable.rate / r;
      c.cables.push_back(cable);
    }
  }
  return out;
}

}  // namespace mcdpr
