// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/trajectory/motion_check.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "mcdpr/model/geometry.h"
#include "mcdpr/planning/plan_check.h"

namespace mcdpr {
namespace {

std::string TimeLabel(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t = %.2f s", t);
  return buf;
}

// The text of a message with its numbers blanked (names such as M2 or T1 are kept): samples
// that break the same bound share it.
std::string Shape(const std::string& message) {
  std::string out;
  const std::size_t colon = message.find(": ");
  bool in_number = false;
  for (std::size_t i = colon == std::string::npos ? 0 : colon; i < message.size(); ++i) {
    const char c = message[i];
    const bool starts = out.empty() || out.back() == ' ' || out.back() == '(';
    const bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
    if (in_number && (digit || c == '.' || c == 'e' || c == '-')) continue;
    in_number = starts && (digit || c == '-');
    out += in_number ? '#' : c;
  }
  return out;
}

// One violation per constraint: its worst sample, with the span of samples that break it.
std::vector<Violation> Grouped(const std::vector<Violation>& all) {
  struct Group {
    Violation worst;
    double first, last;
  };
  std::map<std::string, Group> groups;
  std::vector<std::string> order;
  for (const Violation& v : all) {
    const std::string key = ConstraintKey(v);
    auto it = groups.find(key);
    if (it == groups.end()) {
      groups.emplace(key, Group{v, v.time, v.time});
      order.push_back(key);
    } else {
      it->second.last = v.time;
      if (v.amount > it->second.worst.amount) it->second.worst = v;
    }
  }
  std::vector<Violation> out;
  for (const std::string& key : order) {
    const Group& g = groups[key];
    Violation v = g.worst;
    char span[96];
    std::snprintf(span, sizeof span, "t = %.2f..%.2f s, worst at ", g.first, g.last);
    v.message = span + v.message;
    out.push_back(v);
  }
  return out;
}

}  // namespace

std::string ConstraintKey(const Violation& v) {
  return ToString(v.kind) + "|" + std::to_string(v.component) + "|" + Shape(v.message);
}

MotionCheck CheckMotion(const Scenario& s, const WrenchModel& model,
                        const std::vector<MotionSample>& samples,
                        const std::vector<CommandSample>& commands,
                        const std::function<bool()>& keep_going) {
  MotionCheck result;
  result.samples = static_cast<int>(samples.size());
  std::vector<Violation> all;
  const int p = s.robot.num_bases();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (k % 256 == 255 && keep_going && !keep_going()) return result;
    const MotionSample& m = samples[k];
    const std::string where = TimeLabel(m.t);
    const int step = 1 + static_cast<int>(std::lround(m.t / s.task.dt));
    // The start configuration is given; the motion's business starts after it.
    if (m.t > 0) {
      const std::vector<Violation> pose = CheckPose(s, model, m.x, where, step, m.t);
      all.insert(all.end(), pose.begin(), pose.end());
    }
    auto add = [&](std::vector<Violation>& to, ViolationKind kind, double amount,
                   const std::string& text, int component = -1) {
      to.push_back(Violation{step, kind, amount, where + ": " + text, m.t, component});
    };
    const std::vector<Violation> speed = CheckSpeeds(s, m.v, where, step, m.t);
    all.insert(all.end(), speed.begin(), speed.end());
    std::vector<Obstacle> moving;  // where the moving obstacles are at the sample
    for (const MovingObstacle& o : s.environment.moving_obstacles)
      moving.push_back(ObstacleAt(o, m.t));
    for (int j = 0; j < p; ++j) {
      const BaseSpec& base = s.robot.bases[j];
      const BaseCommand& cmd = commands[k].bases[j];
      // The wheel commands stay within max_wheel_speed; what the limits and the unicycle's
      // constraints cost shows as the distance between the driven and the planned position.
      const double error = (cmd.position - Config::BaseOf(m.x, j)).norm();
      if (error > kTrackingTolerance) {
        char text[128];
        std::snprintf(text, sizeof text, "base %s tracking error %.3g m > %.3g m",
                      base.name.c_str(), error, kTrackingTolerance);
        add(all, ViolationKind::kTracking, error - kTrackingTolerance, text, Config::Base(j));
      }
      if (k > 0) {
        // The commands are what the wheels are asked to do: each change between two commands is
        // an acceleration the motor must deliver.
        const BaseCommand& before = commands[k - 1].bases[j];
        const double dt = m.t - samples[k - 1].t;
        const double accel = std::max(std::abs(cmd.wheel_left - before.wheel_left),
                                      std::abs(cmd.wheel_right - before.wheel_right)) /
                             dt;
        if (dt > 0 && accel > base.max_wheel_acceleration * (1 + kCheckTolerance)) {
          char text[160];
          std::snprintf(text, sizeof text,
                        "base %s wheel acceleration %.4g rad/s^2 > max_wheel_acceleration %.4g "
                        "rad/s^2",
                        base.name.c_str(), accel, base.max_wheel_acceleration);
          add(all, ViolationKind::kWheelAcceleration, accel - base.max_wheel_acceleration, text,
              Config::Base(j));
        }
      }
      // A cable through furniture breaks the scenario as a base on it would: a violation, by the
      // depth it runs in (the NLP keeps each cable clear at its points, check points included).
      const Eigen::Vector3d a = ExitPoint(s.robot, m.x, j);
      const Eigen::Vector3d pos = m.x.head<3>();
      const auto crossing = [&](double depth, const std::string& what) {
        if (depth <= 0) return;
        char text[160];
        std::snprintf(text, sizeof text, "cable %d passes through %s by %.3g m", j + 1,
                      what.c_str(), depth);
        add(all, ViolationKind::kCableCrossing, depth, text, Config::Base(j));
      };
      for (const Table& t : s.environment.tables)
        crossing(SegmentDepthInTable(pos, a, t), "table " + t.name);
      for (const Obstacle& o : s.environment.obstacles)
        crossing(SegmentDepthInObstacle(pos, a, o), "obstacle " + o.name);
      for (const Obstacle& o : moving)
        crossing(SegmentDepthInObstacle(pos, a, o), "moving obstacle " + o.name);
    }
  }
  result.violations = Grouped(all);
  result.per_sample = std::move(all);
  return result;
}

}  // namespace mcdpr
