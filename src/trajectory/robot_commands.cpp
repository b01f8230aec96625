// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/trajectory/robot_commands.h"

#include <cmath>
#include <limits>
#include <optional>

namespace mcdpr {
namespace {

constexpr double kStopped = 1e-4;  // m/s of aimed speed: below this a base does not drive
// Position feedback of the tracking controller, 1/s: an error is halved in about 0.14 s, slow
// enough not to chatter at 100 Hz, fast enough to stay within millimetres of the reference.
constexpr double kPositionGain = 5.0;
// Below kSlow (m/s of aimed speed) a base turns toward the first reference point at least
// kLookAheadDistance (m) away within kLookAheadHorizon (s): a stopped or creeping base turns
// toward its next motion before that motion starts, so it does not have to turn while the
// reference runs away from it. Above kSlow it turns toward the aimed velocity.
constexpr double kSlow = 0.05;
constexpr double kLookAheadDistance = 0.03;
constexpr double kLookAheadHorizon = 1.5;
// A base keeps driving forwards (or backwards) until the other way saves this much turning, rad.
constexpr double kReverseHysteresis = 0.3;

double WrapToPi(double a) { return std::remainder(a, 2 * M_PI); }

// From `from` to base j's first reference point at least kLookAheadDistance away, among the
// samples after `k` up to `horizon` seconds later; none when every one is closer.
std::optional<Eigen::Vector2d> PointAway(const std::vector<MotionSample>& samples, int j,
                                         const Eigen::Vector2d& from, std::size_t k,
                                         double horizon) {
  for (std::size_t m = k + 1; m < samples.size() && samples[m].t - samples[k].t <= horizon; ++m) {
    const Eigen::Vector2d d = Config::BaseOf(samples[m].x, j) - from;
    if (d.norm() >= kLookAheadDistance) return d;
  }
  return std::nullopt;
}

// Wheel speeds of (v, w), scaled down together when one exceeds the limit.
void SetWheels(const BaseSpec& base, BaseCommand& c) {
  const double half = 0.5 * base.wheel_separation;
  c.wheel_left = (c.speed - c.yaw_rate * half) / base.wheel_radius;
  c.wheel_right = (c.speed + c.yaw_rate * half) / base.wheel_radius;
  const double fastest = std::max(std::abs(c.wheel_left), std::abs(c.wheel_right));
  c.saturated = fastest > base.max_wheel_speed;
  if (c.saturated) {
    const double scale = base.max_wheel_speed / fastest;
    c.speed *= scale;
    c.yaw_rate *= scale;
    c.wheel_left *= scale;
    c.wheel_right *= scale;
  }
}

}  // namespace

void IntegrateUnicycle(Eigen::Vector2d& position, double& heading, double v, double w, double dt) {
  const double turn = w * dt;
  // sin(x)/x and (1 - cos x)/x, by their series near 0 where the quotients lose precision.
  const double along = std::abs(turn) < 1e-6 ? 1 - turn * turn / 6 : std::sin(turn) / turn;
  const double across = std::abs(turn) < 1e-6 ? turn / 2 : (1 - std::cos(turn)) / turn;
  const double c = std::cos(heading), s = std::sin(heading);
  position += v * dt * Eigen::Vector2d(along * c - across * s, along * s + across * c);
  heading += turn;
}

double BaseTracker::InitialHeading() const {
  const std::optional<Eigen::Vector2d> d =
      PointAway(samples_, j_, Config::BaseOf(samples_.front().x, j_), 0,
                std::numeric_limits<double>::infinity());
  return d ? std::atan2(d->y(), d->x()) : 0;
}

BaseCommand BaseTracker::Step(std::size_t k, const Eigen::Vector2d& position, double heading) {
  BaseCommand c;
  c.position = position;
  c.heading = heading;
  if (k + 1 >= samples_.size()) return c;
  auto reference = [&](std::size_t m) { return Config::BaseOf(samples_[m].x, j_); };
  const double dt = samples_[k + 1].t - samples_[k].t;
  // Where the reference goes during this sample period, plus the error correction.
  const Eigen::Vector2d aim =
      (reference(k + 1) - reference(k)) / dt + kPositionGain * (reference(k) - position);
  const std::optional<Eigen::Vector2d> toward =
      aim.norm() >= kSlow ? aim : PointAway(samples_, j_, position, k, kLookAheadHorizon);
  double turn = 0;  // none: it holds its heading
  if (toward) {
    const double forward = std::atan2(toward->y(), toward->x());
    const double turn_forward = WrapToPi(forward - heading);
    const double turn_backward = WrapToPi(forward + M_PI - heading);
    const double keep = backward_ ? turn_backward : turn_forward;
    const double flip = backward_ ? turn_forward : turn_backward;
    if (std::abs(flip) + kReverseHysteresis < std::abs(keep)) backward_ = !backward_;
    turn = backward_ ? turn_backward : turn_forward;
  }
  // Aligned by the next sample; it drives with the part of the aim along its mean heading.
  c.yaw_rate = turn / dt;
  const double mid = heading + 0.5 * turn;
  if (aim.norm() > kStopped) c.speed = aim.dot(Eigen::Vector2d(std::cos(mid), std::sin(mid)));
  SetWheels(base_, c);
  return c;
}

double DriveTracker::InitialHeading() const { return samples_.front().x[Config::Heading(j_)]; }

BaseCommand DriveTracker::Step(std::size_t k, const Eigen::Vector2d& position, double heading) {
  // Gains: an error along the base halves in about 0.14 s, as BaseTracker's; the lateral and
  // heading gains put the poles of the linearised error dynamics (s^2 + k_theta s + v^2 k_y) at
  // -1 and -4 1/s at 0.2 m/s.
  constexpr double kAlong = 5.0, kLateral = 100.0, kHeading = 5.0;  // 1/s, 1/m^2, 1/s
  BaseCommand c;
  c.position = position;
  c.heading = heading;
  if (k + 1 >= samples_.size()) return c;
  const MotionSample &a = samples_[k], &b = samples_[k + 1];
  const double dt = b.t - a.t;
  const Eigen::Vector2d from = Config::BaseOf(a.x, j_), to = Config::BaseOf(b.x, j_);
  const double theta0 = a.x[Config::Heading(j_)], turn = b.x[Config::Heading(j_)] - theta0;
  // The arc from the planned pose at t_k to the one at t_k+1: its chord, over its length.
  const double mid = theta0 + 0.5 * turn;
  const double chord = (to - from).dot(Eigen::Vector2d(std::cos(mid), std::sin(mid)));
  const double half = 0.5 * turn;
  const double arc = std::abs(half) < 1e-9 ? 1.0 : half / std::sin(half);
  const double v_ff = chord * arc / dt, w_ff = turn / dt;
  const Eigen::Vector2d d = from - position;
  const double e_x = std::cos(heading) * d.x() + std::sin(heading) * d.y();
  const double e_y = -std::sin(heading) * d.x() + std::cos(heading) * d.y();
  const double e_theta = std::remainder(theta0 - heading, 2 * M_PI);
  c.speed = v_ff * std::cos(e_theta) + kAlong * e_x;
  c.yaw_rate = w_ff + v_ff * kLateral * e_y + kHeading * std::sin(e_theta);
  SetWheels(base_, c);
  return c;
}

std::unique_ptr<WheelController> MakeWheelController(BaseMotion motion, const BaseSpec& base,
                                                     const std::vector<MotionSample>& samples,
                                                     int j) {
  if (motion == BaseMotion::kDrive) return std::make_unique<DriveTracker>(base, samples, j);
  return std::make_unique<BaseTracker>(base, samples, j);
}

double LargestWheelAcceleration(const std::vector<CommandSample>& commands) {
  double largest = 0;
  for (std::size_t k = 1; k < commands.size(); ++k) {
    const double dt = commands[k].t - commands[k - 1].t;
    if (!(dt > 0)) continue;
    for (std::size_t j = 0; j < commands[k].bases.size(); ++j) {
      const BaseCommand &a = commands[k - 1].bases[j], &b = commands[k].bases[j];
      largest = std::max({largest, std::abs(b.wheel_left - a.wheel_left) / dt,
                          std::abs(b.wheel_right - a.wheel_right) / dt});
    }
  }
  return largest;
}

std::vector<CommandSample> MakeCommands(const Scenario& s, const WrenchModel& model,
                                        const std::vector<MotionSample>& samples, BaseMotion motion,
                                        const std::function<bool()>& keep_going) {
  const int p = s.robot.num_bases();
  std::vector<CommandSample> out(samples.size());
  for (int j = 0; j < p; ++j) {
    const std::unique_ptr<WheelController> tracker =
        MakeWheelController(motion, s.robot.bases[j], samples, j);
    Eigen::Vector2d position = Config::BaseOf(samples.front().x, j);
    double heading = tracker->InitialHeading();
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const BaseCommand c = tracker->Step(k, position, heading);
      if (k + 1 < samples.size()) {
        IntegrateUnicycle(position, heading, c.speed, c.yaw_rate, samples[k + 1].t - samples[k].t);
      }
      out[k].bases.push_back(c);
    }
  }
  std::vector<double> initial_length(p, 0.0);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (k % 256 == 255 && keep_going && !keep_going()) {
      out.resize(k);
      return out;
    }
    const MotionSample& m = samples[k];
    CommandSample& c = out[k];
    c.t = m.t;
    const PoseEvaluation e = model.Evaluate(m.x);
    c.capacity_margin = e.margin.value;
    if (e.tension.feasible) {
      c.tensions = e.tension.tensions;
      c.holding = c.tensions;
    } else {
      Eigen::Matrix3Xd w(3, p);
      for (int j = 0; j < p; ++j) w.col(j) = e.cables[j].direction;
      const TensionDistribution held = DistributeTensions(
          w, model.rws().center, Eigen::VectorXd::Constant(p, model.tension_min()),
          Eigen::VectorXd::Constant(p, model.tension_max()));
      if (held.feasible) c.holding = held.tensions;
    }
    for (int j = 0; j < p; ++j) {
      const Eigen::Vector3d d = ExitPoint(s.robot, m.x, j) - m.x.head<3>();
      const Eigen::Vector3d dv(m.v[Config::Base(j)] - m.v[0], m.v[Config::Base(j, 1)] - m.v[1],
                               -m.v[2]);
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
