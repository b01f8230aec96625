// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/plan_check.h"

#include <algorithm>
#include <cmath>

#include "../common/format.h"
#include "mcdpr/model/geometry.h"

namespace mcdpr {
namespace {

// Three significant digits: messages name the values, the plan file keeps them exactly.
std::string Num(double v) { return detail::FormatNumber(v, 3); }

// Collects violations at one location (a node or a sample).
class Collector {
 public:
  Collector(std::string where, int step, double time, double tol, std::vector<Violation>& out)
      : where_(std::move(where)), step_(step), time_(time), tol_(tol), out_(out) {}

  // Adds a violation when value > bound + tol (Upper) or value < bound - tol (Lower).
  void Upper(ViolationKind kind, const std::string& what, double value,
             const std::string& bound_name, double bound, const std::string& unit,
             int component = -1) {
    if (value > bound + tol_) {
      Add(kind, value - bound,
          what + " " + Num(value) + unit + " > " + bound_name + " " + Num(bound) + unit, component);
    }
  }
  void Lower(ViolationKind kind, const std::string& what, double value,
             const std::string& bound_name, double bound, const std::string& unit,
             int component = -1) {
    if (value < bound - tol_) {
      Add(kind, bound - value,
          what + " " + Num(value) + unit + " < " + bound_name + " " + Num(bound) + unit, component);
    }
  }
  void Add(ViolationKind kind, double amount, const std::string& text, int component = -1) {
    out_.push_back(Violation{step_, kind, amount, where_ + ": " + text, time_, component});
  }

 private:
  std::string where_;
  int step_;
  double time_;
  double tol_;
  std::vector<Violation>& out_;
};

// "waypoint P2 (step 32)" at a waypoint's step, else "step 17".
std::string NodeName(const Scenario& s, int node) {
  for (const Waypoint& w : s.task.waypoints) {
    if (w.step == node + 1)
      return "waypoint " + w.name + " (step " + std::to_string(node + 1) + ")";
  }
  return "step " + std::to_string(node + 1);
}

const char* kAxes = "xyz";

}  // namespace

std::vector<Violation> CheckPose(const Scenario& s, const WrenchModel& model,
                                 const Eigen::VectorXd& x, const std::string& where, int step,
                                 double time, double tol) {
  std::vector<Violation> out;
  Collector c(where, step, time, tol, out);
  const int p = s.robot.num_bases();
  const Environment& env = s.environment;
  const Eigen::Vector3d pos = x.head<3>();
  for (int a = 0; a < 2; ++a) {
    const std::string ax(1, kAxes[a]);
    c.Lower(ViolationKind::kFloor, "platform " + ax, pos[a], "floor min", env.floor_min[a], " m",
            a);
    c.Upper(ViolationKind::kFloor, "platform " + ax, pos[a], "floor max", env.floor_max[a], " m",
            a);
    for (int j = 0; j < p; ++j) {
      const std::string what = "base " + s.robot.bases[j].name + " " + ax;
      const int k = Config::Base(j, a);
      c.Lower(ViolationKind::kFloor, what, x[k], "floor min", env.floor_min[a], " m", k);
      c.Upper(ViolationKind::kFloor, what, x[k], "floor max", env.floor_max[a], " m", k);
    }
  }
  c.Lower(ViolationKind::kPlatformZ, "platform z", pos.z(), "platform_z min",
          s.planner.platform_z_min, " m", 2);
  c.Upper(ViolationKind::kPlatformZ, "platform z", pos.z(), "platform_z max",
          s.planner.platform_z_max, " m", 2);
  const PoseEvaluation e = model.Evaluate(x);
  for (int j = 0; j < p; ++j) {
    const std::string& name = s.robot.bases[j].name;
    const std::string cable = "cable " + std::to_string(j + 1) + " length";
    c.Lower(ViolationKind::kCableLength, cable, e.cables[j].length, "length_min",
            s.robot.cables.length_min, " m");
    c.Upper(ViolationKind::kCableLength, cable, e.cables[j].length, "length_max",
            s.robot.cables.length_max, " m");
    const Eigen::Vector2d b = Config::BaseOf(x, j);
    for (int h = 0; h < j; ++h) {
      c.Lower(ViolationKind::kBaseDistance,
              "distance of bases " + s.robot.bases[h].name + " and " + name,
              (b - Config::BaseOf(x, h)).norm(), "min_base_distance", s.robot.min_base_distance,
              " m");
    }
    int nearest = -1;
    const double clearance = InflatedClearance(b, Inflation(s.robot.bases[j], env), env, &nearest);
    c.Lower(ViolationKind::kClearance,
            "base " + name + " clearance to the inflated " + ObstacleName(env, nearest), clearance,
            "zero", 0.0, " m", Config::Base(j));
    if (!env.moving_obstacles.empty()) {
      // At a node (time < 0) the obstacles are where they are at the node's time.
      const double at = time >= 0 ? time : (step - 1) * s.task.dt;
      int moving = -1;
      const double gap = MovingClearance(b, at, Inflation(s.robot.bases[j], env), env, &moving);
      // A non-finite position is nearest to none: its message names the first obstacle.
      c.Lower(ViolationKind::kClearance,
              "base " + name + " clearance to the inflated moving obstacle " +
                  env.moving_obstacles[std::max(moving, 0)].name,
              gap, "zero", 0.0, " m", Config::Base(j));
    }
    if (e.cables[j].interval.empty()) {
      c.Add(ViolationKind::kTipping, 1.0, "base " + name + " tips whatever its cable tension");
    }
  }
  if (std::isfinite(e.margin.value)) {
    c.Lower(ViolationKind::kCapacityMargin, "capacity margin", e.margin.value, "zero", 0.0, " N");
  }
  if (e.margin.value >= 0 && !e.tension.feasible) {
    c.Add(ViolationKind::kTension, e.tension.residual, "no tension vector balances the platform");
  }
  return out;
}

std::vector<Violation> CheckSpeeds(const Scenario& s, const Eigen::VectorXd& v,
                                   const std::string& where, int step, double time, double tol) {
  std::vector<Violation> out;
  Collector c(where, step, time, tol, out);
  for (int k = 0; k < v.size(); ++k) {
    if (Config::IsHeading(k)) continue;  // a turn rate: the wheel bounds limit it
    const bool platform = k < Config::kPlatformSize;
    const int j = Config::BaseOfComponent(k);
    const std::string what =
        platform ? std::string("platform speed along ") + kAxes[k]
                 : "base " + s.robot.bases[j].name + " speed along " + kAxes[k - Config::Base(j)];
    c.Upper(ViolationKind::kSpeed, what, std::abs(v[k]), "max_speed",
            platform ? s.planner.max_speed_platform : s.planner.max_speed_base, " m/s", k);
  }
  return out;
}

std::vector<Violation> CheckNodes(const Scenario& s, const WrenchModel& model,
                                  const std::vector<Eigen::VectorXd>& nodes, double tol) {
  std::vector<Violation> out;
  const int p = s.robot.num_bases();
  const int n = static_cast<int>(nodes.size());
  if (n != s.task.steps) {
    Collector(NodeName(s, 0), 1, -1, tol, out)
        .Add(ViolationKind::kSteps, std::abs(n - s.task.steps),
             "plan has " + std::to_string(n) + " nodes, the task has " +
                 std::to_string(s.task.steps));
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd& x = nodes[i];
    Collector c(NodeName(s, i), i + 1, -1, tol, out);
    if (i == 0) {
      c.Upper(ViolationKind::kStart, "platform distance to task.start",
              (x.head<3>() - s.task.start).norm(), "tolerance", 0, " m");
      for (int j = 0; j < p; ++j) {
        c.Upper(ViolationKind::kStart, "base " + s.robot.bases[j].name + " distance to its start",
                (Config::BaseOf(x, j) - s.robot.bases[j].start).norm(), "tolerance", 0, " m");
      }
    }
    for (const Waypoint& w : s.task.waypoints) {
      if (w.step == i + 1) {
        c.Upper(ViolationKind::kWaypoint, "platform distance to " + w.name,
                (x.head<3>() - w.position).norm(), "tolerance", 0, " m");
      }
    }
    if (i == 0) {
      // The start is the task's, not the plan's: the precheck holds it to the per-pose
      // constraints before planning (task_precheck.h).
      continue;
    }
    const std::vector<Violation> speed =
        CheckSpeeds(s, (x - nodes[i - 1]) / s.task.dt, NodeName(s, i), i + 1, -1, tol);
    out.insert(out.end(), speed.begin(), speed.end());
    const std::vector<Violation> pose = CheckPose(s, model, x, NodeName(s, i), i + 1, -1, tol);
    out.insert(out.end(), pose.begin(), pose.end());
  }
  return out;
}

}  // namespace mcdpr
