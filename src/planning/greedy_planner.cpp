// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/greedy_planner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "mcdpr/model/geometry.h"
#include "mcdpr/planning/plan_check.h"
#include "mcdpr/planning/platform_path.h"
#include "mcdpr/planning/task_precheck.h"

namespace mcdpr {
namespace {

// An empty available wrench set has no finite mu: it counts as this much violation.
constexpr double kEmptyAwsViolation = 1e3;

// How good a configuration is for the step: admissible ones (violation 0) by their Eq. (13)
// term, the others by how far they break the constraints.
struct Rating {
  double violation = 0;  // sum of the amounts past every bound (mixed units)
  double score = 0;      // -k1 mu + k2 sum_j |b_j - b_j,prev|^2
  bool operator<(const Rating& o) const {
    return violation != o.violation ? violation < o.violation : score < o.score;
  }
};

class StepRater {
 public:
  StepRater(const Scenario& s, const WrenchModel& model, const Tightening& t)
      : s_(s), model_(model), t_(t), ws_(model.MakeWorkspace()) {}

  Rating Rate(const Eigen::VectorXd& x, const Eigen::VectorXd& previous, int node) {
    Rating r;
    for (const Violation& v : CheckPose(s_, model_, x, "", node + 1, -1)) r.violation += v.amount;
    r.violation += TighteningShortfall(x, node);
    const double mu = model_.CapacityMarginValue(x, ws_);
    if (!std::isfinite(mu)) r.violation += kEmptyAwsViolation;
    double motion = 0;
    for (int j = 0; j < s_.robot.num_bases(); ++j) {
      motion += (Config::BaseOf(x, j) - Config::BaseOf(previous, j)).squaredNorm();
    }
    r.score = -s_.planner.weight_capacity_margin * (std::isfinite(mu) ? mu : 0) +
              s_.planner.weight_base_motion * motion;
    return r;
  }

 private:
  // How far the bases are inside the tightened floor and clearance bounds' margins.
  double TighteningShortfall(const Eigen::VectorXd& x, int node) const {
    double out = 0;
    const Environment& env = s_.environment;
    for (int j = 0; j < s_.robot.num_bases(); ++j) {
      if (!t_.bound_margin.empty()) {
        for (int a = 0; a < 2; ++a) {
          const int k = Config::Base(j, a);
          const double m = t_.bound_margin[node][k];
          out += std::max(0.0, env.floor_min[a] + m - x[k]) +
                 std::max(0.0, x[k] - (env.floor_max[a] - m));
        }
      }
      if (!t_.clearance_margin.empty() && t_.clearance_margin[node][j] > 0) {
        const double clearance =
            InflatedClearance(Config::BaseOf(x, j), Inflation(s_.robot.bases[j], env), env);
        out += std::max(0.0, t_.clearance_margin[node][j] - clearance);
      }
    }
    return out;
  }

  const Scenario& s_;
  const WrenchModel& model_;
  const Tightening& t_;
  WrenchWorkspace ws_;
};

struct Walk {
  std::vector<Eigen::VectorXd> nodes;
  int sweeps = 0;
  int stuck = -1;  // first node (0-based) without an admissible move, -1: none
  bool complete = true;
};

// One greedy walk over the platform path with `levels` x `levels` candidate moves per base.
Walk WalkSteps(const Scenario& s, const WrenchModel& model, const PlannerOptions& options,
               const std::vector<Eigen::Vector3d>& platform, int levels, int max_sweeps,
               const std::function<double()>& elapsed) {
  const Tightening& t = options.tightening;
  const int n = s.task.steps, p = s.robot.num_bases(), half = levels / 2;
  const double reach = s.planner.max_speed_base * s.task.dt;
  // Base j's speed box at node i as a fraction of reach per axis (the tightening's scale).
  const auto scale = [&](int i, int j) -> Eigen::Vector2d {
    if (t.speed_scale.empty()) return Eigen::Vector2d::Ones();
    return Config::BaseOf(t.speed_scale[i], j);
  };

  StepRater rater(s, model, t);
  Walk walk;
  walk.nodes = {StartState(s)};
  for (int i = 1; i < n; ++i) {
    const Eigen::VectorXd previous = walk.nodes.back();
    Eigen::VectorXd x = previous;
    x.head<3>() = platform[i];
    Rating current = rater.Rate(x, previous, i);
    // The sweeps start from the better of holding still and the formation carried along by the
    // platform's step (within the speed box): the two local choices a walk most often needs.
    Eigen::VectorXd carried = x;
    const Eigen::Vector2d shift = (platform[i] - platform[i - 1]).head<2>();
    for (int j = 0; j < p; ++j) {
      const Eigen::Vector2d box = reach * scale(i, j);
      Config::BaseOf(carried, j) += shift.cwiseMax(-box).cwiseMin(box);
    }
    if (const Rating r = rater.Rate(carried, previous, i); r < current) {
      current = r;
      x = carried;
    }
    for (int sweep = 0; sweep < max_sweeps; ++sweep, ++walk.sweeps) {
      bool changed = false;
      for (int j = 0; j < p; ++j) {
        const Eigen::Vector2d from = Config::BaseOf(previous, j);
        const Eigen::Vector2d step = reach / half * scale(i, j);
        Eigen::Vector2d best = Config::BaseOf(x, j);
        for (int u = -half; u <= half; ++u) {
          for (int v = -half; v <= half; ++v) {
            Eigen::VectorXd y = x;
            Config::BaseOf(y, j) = from + Eigen::Vector2d(u * step.x(), v * step.y());
            const Rating r = rater.Rate(y, previous, i);
            if (r < current) {
              current = r;
              best = Config::BaseOf(y, j);
            }
          }
        }
        if (best != Config::BaseOf(x, j)) {
          Config::BaseOf(x, j) = best;
          changed = true;
        }
      }
      if (!changed) break;
    }
    if (current.violation > 0 && walk.stuck < 0) walk.stuck = i;
    walk.nodes.push_back(x);
    if ((options.on_iteration &&
         !options.on_iteration({i, current.score, current.violation, 0, elapsed(), {}})) ||
        options.stopped()) {
      walk.complete = false;
      break;
    }
  }
  while (static_cast<int>(walk.nodes.size()) < n) walk.nodes.push_back(walk.nodes.back());
  return walk;
}

std::string MovesName(int levels) {
  return std::to_string(levels) + " x " + std::to_string(levels) + " moves";
}

}  // namespace

GreedyPlanner::GreedyPlanner(GreedySettings settings) : settings_(settings) {
  if (settings_.levels < 3 || settings_.levels % 2 == 0) {
    throw std::invalid_argument("GreedySettings::levels must be odd and >= 3, got " +
                                std::to_string(settings_.levels));
  }
  if (settings_.max_levels < settings_.levels) {
    throw std::invalid_argument("GreedySettings::max_levels < levels");
  }
  if (settings_.max_sweeps < 1) throw std::invalid_argument("GreedySettings::max_sweeps < 1");
}

Plan GreedyPlanner::Solve(const RobotModel& m, const PlannerOptions& options) const {
  const Scenario& s = m.scenario;
  const auto begin = std::chrono::steady_clock::now();
  const std::function<double()> elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  const WrenchModel& model = *m.wrench;
  std::vector<Violation> blocked = PrecheckTask(m);
  // Finer moves cannot make a waypoint reachable that no motion within the limits reaches: walk
  // once.
  const int max_levels = blocked.empty() ? settings_.max_levels : settings_.levels;
  const std::vector<Eigen::Vector3d> platform =
      PlatformPath(s, options.tightening.speed_scale, &blocked);

  Walk walk;
  int levels = settings_.levels, sweeps = 0;
  std::string history;
  for (;; levels += 2) {
    walk = WalkSteps(s, model, options, platform, levels, settings_.max_sweeps, elapsed);
    sweeps += walk.sweeps;
    if (!walk.complete || walk.stuck < 0 || levels + 2 > max_levels) break;
    history += "; " + MovesName(levels) + " stuck at step " + std::to_string(walk.stuck + 1);
  }

  Plan plan = MakePlan(s, model, std::move(walk.nodes));
  plan.planner = name();
  plan.initial_guess = "none: greedy walk from the start";
  plan.violations.insert(plan.violations.begin(), blocked.begin(), blocked.end());
  std::string message;
  if (!walk.complete) {
    message = "stopped by the caller";
  } else if (walk.stuck >= 0) {
    message = "no admissible base move at step " + std::to_string(walk.stuck + 1);
  } else {
    message = "walked all " + std::to_string(s.task.steps) + " steps";
  }
  plan.solver = {"greedy", sweeps, elapsed(), message + " with " + MovesName(levels) + history,
                 "",       {}};
  if (!walk.complete) {
    plan.status = PlanStatus::kFailed;
  } else {
    plan.status = plan.violations.empty() ? PlanStatus::kFeasible : PlanStatus::kInfeasible;
  }
  return plan;
}

std::optional<Refusal> GreedyRefusal(const Scenario& s) {
  const double p = s.robot.num_bases();
  const double work = static_cast<double>(s.task.steps) * p * p;
  if (work <= kMaxGreedyWork) return std::nullopt;
  char text[320];
  std::snprintf(text, sizeof text,
                "task.steps, robot.bases: a greedy walk of N = %d steps with %d bases (N p^2 = "
                "%.0f) is above its limit of %.0f (about 20 s); plan fewer steps or bases, or "
                "with the transcription",
                s.task.steps, s.robot.num_bases(), work, kMaxGreedyWork);
  return Refusal{RefusalReason::kTooMuchWork, text};
}

std::optional<Refusal> GreedyPlanner::RefusalOf(const RobotModel& model) const {
  return GreedyRefusal(model.scenario);
}

}  // namespace mcdpr
