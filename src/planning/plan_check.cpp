#include "mcdpr/planning/plan_check.h"

#include <cmath>
#include <sstream>

#include "mcdpr/model/geometry.h"

namespace mcdpr {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

class Collector {
 public:
  Collector(const Scenario& s, double tol) : s_(s), tol_(tol) {}

  // Where: "waypoint P2 (step 32)" at a waypoint's step, else "step 17".
  std::string Where(int node) const {
    for (const Waypoint& w : s_.task.waypoints) {
      if (w.step == node + 1)
        return "waypoint " + w.name + " (step " + std::to_string(node + 1) + ")";
    }
    return "step " + std::to_string(node + 1);
  }
  // Adds a violation when value > bound + tol (upper) or value < bound - tol (lower).
  void Upper(int node, const std::string& kind, const std::string& what, double value,
             const std::string& bound_name, double bound, const std::string& unit) {
    if (value > bound + tol_) {
      add(node, kind, value - bound,
          what + " " + Num(value) + unit + " > " + bound_name + " " + Num(bound) + unit);
    }
  }
  void Lower(int node, const std::string& kind, const std::string& what, double value,
             const std::string& bound_name, double bound, const std::string& unit) {
    if (value < bound - tol_) {
      add(node, kind, bound - value,
          what + " " + Num(value) + unit + " < " + bound_name + " " + Num(bound) + unit);
    }
  }
  void add(int node, const std::string& kind, double amount, const std::string& text) {
    out.push_back(Violation{node + 1, kind, amount, Where(node) + ": " + text});
  }
  std::vector<Violation> out;

 private:
  const Scenario& s_;
  double tol_;
};

}  // namespace

std::vector<Violation> CheckNodes(const Scenario& s, const WrenchModel& model,
                                  const std::vector<Eigen::VectorXd>& nodes, double tol) {
  Collector c(s, tol);
  const int p = s.robot.num_bases();
  const int n = static_cast<int>(nodes.size());
  if (n != s.task.steps) {
    c.add(0, "steps", std::abs(n - s.task.steps),
          "plan has " + std::to_string(n) + " nodes, the task has " + std::to_string(s.task.steps));
  }
  const Environment& env = s.environment;
  const PlannerSettings& pl = s.planner;
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd& x = nodes[i];
    const Eigen::Vector3d pos = x.head<3>();
    if (i == 0) {
      c.Upper(0, "start", "platform distance to task.start", (pos - s.task.start).norm(),
              "tolerance", 0, " m");
      for (int j = 0; j < p; ++j) {
        c.Upper(0, "start", "base " + s.robot.bases[j].name + " distance to its start",
                (x.segment<2>(3 + 2 * j) - s.robot.bases[j].start).norm(), "tolerance", 0, " m");
      }
    }
    for (const Waypoint& w : s.task.waypoints) {
      if (w.step == i + 1) {
        c.Upper(i, "waypoint", "platform distance to " + w.name, (pos - w.position).norm(),
                "tolerance", 0, " m");
      }
    }
    const char* axes = "xy";
    for (int a = 0; a < 2; ++a) {
      const std::string ax(1, axes[a]);
      c.Lower(i, "floor", "platform " + ax, pos[a], "floor min", env.floor_min[a], " m");
      c.Upper(i, "floor", "platform " + ax, pos[a], "floor max", env.floor_max[a], " m");
      for (int j = 0; j < p; ++j) {
        const std::string what = "base " + s.robot.bases[j].name + " " + ax;
        c.Lower(i, "floor", what, x[3 + 2 * j + a], "floor min", env.floor_min[a], " m");
        c.Upper(i, "floor", what, x[3 + 2 * j + a], "floor max", env.floor_max[a], " m");
      }
    }
    c.Lower(i, "platform_z", "platform z", pos.z(), "platform_z min", pl.platform_z_min, " m");
    c.Upper(i, "platform_z", "platform z", pos.z(), "platform_z max", pl.platform_z_max, " m");
    if (i > 0) {
      const Eigen::VectorXd v = (x - nodes[i - 1]) / s.task.dt;
      for (int k = 0; k < v.size(); ++k) {
        const bool platform = k < 3;
        const std::string what = platform ? std::string("platform speed along ") + "xyz"[k]
                                          : "base " + s.robot.bases[(k - 3) / 2].name +
                                                " speed along " + axes[(k - 3) % 2];
        c.Upper(i, "speed", what, std::abs(v[k]), "max_speed",
                platform ? pl.max_speed_platform : pl.max_speed_base, " m/s");
      }
    }
    if (i == 0) continue;  // the start is given; its own feasibility is the scenario's
    const PoseEvaluation e = model.Evaluate(x);
    for (int j = 0; j < p; ++j) {
      const std::string cable = "cable " + std::to_string(j + 1) + " length";
      c.Lower(i, "cable_length", cable, e.cables[j].length, "length_min", s.robot.cables.length_min,
              " m");
      c.Upper(i, "cable_length", cable, e.cables[j].length, "length_max", s.robot.cables.length_max,
              " m");
      const Eigen::Vector2d b = x.segment<2>(3 + 2 * j);
      for (int h = 0; h < j; ++h) {
        c.Lower(i, "base_distance",
                "distance of bases " + s.robot.bases[h].name + " and " + s.robot.bases[j].name,
                (b - x.segment<2>(3 + 2 * h)).norm(), "min_base_distance",
                s.robot.min_base_distance, " m");
      }
      int nearest = -1;
      const double clearance =
          InflatedClearance(b, Inflation(s.robot.bases[j], env), env, &nearest);
      c.Lower(i, "clearance",
              "base " + s.robot.bases[j].name + " clearance to the inflated " +
                  ObstacleName(env, nearest),
              clearance, "zero", 0.0, " m");
      if (e.cables[j].interval.empty()) {
        c.add(i, "tipping", 1.0,
              "base " + s.robot.bases[j].name + " tips whatever its cable tension");
      }
    }
    if (std::isfinite(e.margin.value)) {
      c.Lower(i, "capacity_margin", "capacity margin", e.margin.value, "zero", 0.0, " N");
    }
    if (e.margin.value >= 0 && !e.tension.feasible) {
      c.add(i, "tension", e.tension.residual, "no tension vector balances the platform");
    }
  }
  return c.out;
}

}  // namespace mcdpr
