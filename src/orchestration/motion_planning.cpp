// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/orchestration/motion_planning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "mcdpr/model/resample.h"
#include "mcdpr/trajectory/drive_profile.h"

namespace mcdpr {

namespace {

// Slack added to every tightening, so that the next plan clears the bound rather than touches it.
constexpr double kSpeedSlack = 0.97;       // factor
constexpr double kBoundSlack = 1e-3;       // m
constexpr double kClearanceSlack = 2e-3;   // m
constexpr double kTrackingSlowdown = 0.8;  // factor on a base's max_speed where it lags
constexpr int kReach = 2;                  // nodes tightened on each side of a violating interval

// The spline starts and ends with zero velocity and acceleration, so it overshoots a first or
// last Euler step that is already at max_speed: those steps get a ramp from the start (max_speed
// times kEndRamp on the first and last two steps).
constexpr double kEndRamp[] = {0.5, 0.8};

Tightening EndRamp(const Scenario& task) {
  const int n = task.task.steps, size = Config::Size(task.robot.num_bases());
  Tightening t;
  t.speed_scale.assign(n, Eigen::VectorXd::Ones(size));
  for (int k = 0; k < 2; ++k) {
    if (1 + k < n) t.speed_scale[1 + k].setConstant(kEndRamp[k]);
    if (n - 1 - k > 1 + k) t.speed_scale[n - 1 - k].setConstant(kEndRamp[k]);
  }
  return t;
}

// The constraints a point of the differential-drive NLP holds: every pose constraint.
bool HeldAtAPoint(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::kFloor:
    case ViolationKind::kPlatformZ:
    case ViolationKind::kCableLength:
    case ViolationKind::kBaseDistance:
    case ViolationKind::kClearance:
    case ViolationKind::kTipping:
    case ViolationKind::kCapacityMargin:
    case ViolationKind::kTension:
    case ViolationKind::kCableCrossing:
      return true;
    default:
      return false;
  }
}

}  // namespace

int AddCheckTimes(const Scenario& task, const std::vector<Violation>& sample_violations,
                  Tightening& t) {
  // Each constraint's violating samples, and the worst of them in each interval.
  std::map<std::string, std::map<double, double>> amounts;  // key -> time -> amount
  std::map<std::pair<int, std::string>, const Violation*> worst;
  for (const Violation& v : sample_violations) {
    if (v.time <= 0 || !HeldAtAPoint(v.kind)) continue;
    const std::string key = ConstraintKey(v);
    amounts[key][v.time] = v.amount;
    const int k = static_cast<int>(v.time / task.task.dt);
    const Violation*& w = worst[{k, key}];
    if (!w || v.amount > w->amount) w = &v;
  }
  int added = 0;
  for (const auto& [where, v] : worst) {
    // Where the violation peaks between the samples: the vertex of the parabola through the
    // worst sample and its two neighbours, when they break the constraint too. Held there, the
    // constraint holds at the samples around it to third order in their spacing.
    double time = v->time;
    const std::map<double, double>& line = amounts[where.second];
    const auto at = line.find(v->time);
    if (at != line.begin() && std::next(at) != line.end()) {
      const auto before = std::prev(at), after = std::next(at);
      const double h = at->first - before->first;
      const double curvature = before->second - 2 * at->second + after->second;
      if (std::abs(after->first - at->first - h) < 1e-9 && curvature < 0) {
        const double shift = 0.5 * h * (before->second - after->second) / curvature;
        time += std::clamp(shift, -h, h);
      }
    }
    const bool known = std::any_of(t.check_times.begin(), t.check_times.end(),
                                   [&](double c) { return std::abs(c - time) < 1e-9; });
    if (known) continue;
    t.check_times.push_back(time);
    ++added;
  }
  std::sort(t.check_times.begin(), t.check_times.end());
  return added;
}

bool TightenAround(const Scenario& task, const std::vector<Violation>& sample_violations,
                   Tightening& t) {
  const int n = task.task.steps, p = task.robot.num_bases(), size = Config::Size(p);
  if (t.speed_scale.empty()) t.speed_scale.assign(n, Eigen::VectorXd::Ones(size));
  if (t.bound_margin.empty()) t.bound_margin.assign(n, Eigen::VectorXd::Zero(size));
  if (t.clearance_margin.empty()) t.clearance_margin.assign(n, Eigen::VectorXd::Zero(p));
  // The worst demand of this round per node and component, applied once.
  std::vector<Eigen::VectorXd> scale(n, Eigen::VectorXd::Ones(size));
  std::vector<Eigen::VectorXd> margin(n, Eigen::VectorXd::Zero(size));
  std::vector<Eigen::VectorXd> clearance(n, Eigen::VectorXd::Zero(p));
  bool any = false;
  for (const Violation& v : sample_violations) {
    if (v.time < 0 || v.component < 0 || v.component >= size) continue;
    const int k = v.component, j = Config::BaseOfComponent(k);
    // The spline between nodes i and i + 1 depends mostly on the nodes nearest to them.
    const int i = std::clamp(static_cast<int>(v.time / task.task.dt), 0, n - 2);
    for (int node = std::max(1, i - kReach + 1); node <= std::min(n - 1, i + kReach); ++node) {
      if (v.kind == ViolationKind::kSpeed) {
        const double bound = k < 3 ? task.planner.max_speed_platform : task.planner.max_speed_base;
        scale[node][k] = std::min(scale[node][k], kSpeedSlack * bound / (bound + v.amount));
      } else if (v.kind == ViolationKind::kFloor || v.kind == ViolationKind::kPlatformZ) {
        margin[node][k] = std::max(margin[node][k], v.amount + kBoundSlack);
      } else if (v.kind == ViolationKind::kClearance) {
        clearance[node][j] = std::max(clearance[node][j], v.amount + kClearanceSlack);
      } else if (v.kind == ViolationKind::kTracking) {
        Config::BaseOf(scale[node], j).setConstant(kTrackingSlowdown);
      } else {
        continue;
      }
      any = true;
    }
  }
  for (int node = 0; node < n; ++node) {
    t.speed_scale[node] = t.speed_scale[node].cwiseProduct(scale[node]);
    t.bound_margin[node] += margin[node];
    t.clearance_margin[node] += clearance[node];
  }
  return any;
}

namespace {

MotionPlan PlanNodesAndMotion(const Planner& planner, const RobotModel& model,
                              const PlannerOptions& options, double sample_rate,
                              int max_refinements, int max_repairs) {
  RobotModel refined = model;  // the task as planned: its grid changes with each refinement
  const Scenario& task = refined.scenario;
  PlannerOptions opts = options;
  std::vector<StartSummary> first_starts;
  if (max_repairs > 0 && opts.tightening.empty() && !planner.PlansTheMotion())
    opts.tightening = EndRamp(task);
  for (int refinement = 0;; ++refinement) {
    std::optional<MotionPlan> best;  // the last motion whose nodes were planned
    std::string note;  // why the repairs stopped, when the motion still breaks a constraint
    for (int repair = 0;; ++repair) {
      Plan plan = planner.Solve(refined, opts);
      // The later solves are warm starts of the first: its starts stay on the record.
      if (plan.starts.empty()) plan.starts = first_starts;
      if (first_starts.empty()) first_starts = plan.starts;
      plan.refinements = refinement;
      plan.repairs = repair;
      plan.check_times = opts.tightening.check_times;
      // Stopped: the caller discards the run, so no motion is profiled.
      if (opts.stopped()) return MotionPlan{task, std::move(plan), {}, {}, {}, {}};
      // A repair must meet its tightened bounds at every node; else the motion before it is the
      // answer. One that stops short of IPOPT's tolerances (acceptable level, iteration limit)
      // but holds every constraint is kept: its status says `feasible`, and a motion that holds
      // them between the nodes too is worth more than an optimum whose motion breaks one.
      const bool accepted = Planned(plan.status);
      const PlanStatus status = plan.status;
      MotionPlan out = ProfilePlan(refined, std::move(plan), sample_rate, opts.keep_going);
      if (opts.stopped()) return out;
      if (!accepted) {
        if (!best) return out;
        note = "repair " + std::to_string(repair) + " ended " + ToString(status) +
               ": the motion before it is kept";
        break;
      }
      const bool done = out.plan.motion_violations.empty();
      best = std::move(out);
      if (done) break;
      if (repair == max_repairs) {
        note = "the repairs reached their limit of " + std::to_string(max_repairs) + " (--repairs)";
        break;
      }
      // The differential-drive NLP holds the pose constraints at the points where the motion
      // broke them; the paper's, whose motion is fitted afterwards, tightens its nodes' bounds.
      const bool more = planner.PlansTheMotion()
                            ? AddCheckTimes(task, best->sample_violations, opts.tightening) > 0
                            : TightenAround(task, best->sample_violations, opts.tightening);
      if (!more) {
        note = "no repair holds what remains (" +
               ToString(best->plan.motion_violations.front().kind) +
               (planner.PlansTheMotion() ? "): it is broken where the NLP already holds it"
                                         : "): no bound of the nodes tightens it");
        break;
      }
      opts.warm_start = best->plan.nodes;
      opts.warm_start_drive = best->plan.drive;
      // Added points extend the NLP's sets and blocks at their ends (planner.h): the multipliers
      // of the points it had still fit.
      opts.warm_start_multipliers = best->plan.multipliers;
    }
    if (!best->plan.motion_violations.empty()) best->plan.repair_note = note;
    if (best->plan.motion_violations.empty() || refinement == max_refinements) return *best;
    // Twice as fine, warm-started from the motion at the new node times.
    const Plan& coarse = best->plan;
    const double coarse_dt = task.task.dt;
    // The same robot and room on a finer grid: the derived models still hold.
    refined.scenario = Resampled(task, 2 * (task.task.steps - 1) + 1, task.task.dt / 2);
    std::vector<Eigen::VectorXd> start;
    opts.warm_start_drive.clear();
    if (coarse.drive.empty()) {
      const MotionProfile profile(coarse.nodes, coarse_dt);
      for (int i = 0; i < task.task.steps; ++i) start.push_back(profile.At(i * task.task.dt).x);
    } else {
      const DriveProfile profile(task.robot, coarse.nodes, coarse.drive, coarse_dt);
      for (int i = 0; i < task.task.steps; ++i) {
        const double t = i * task.task.dt;
        const MotionSample m = profile.At(t);
        start.push_back(m.x);
        DriveNode d{m.v.head<3>(), {}};
        for (int j = 0; j < task.robot.num_bases(); ++j) d.wheels.push_back(profile.Wheels(t, j));
        opts.warm_start_drive.push_back(d);
      }
    }
    opts.warm_start = start;
    opts.warm_start_multipliers = {};  // another NLP: N has doubled
    // The added points keep their times; the tightened bounds were the coarse nodes'.
    Tightening finer;
    finer.check_times = opts.tightening.check_times;
    opts.tightening = finer;
  }
}

}  // namespace

MotionPlan PlanMotion(const Planner& planner, const Scenario& scenario,
                      const PlannerOptions& options, double sample_rate, int max_refinements,
                      int max_repairs) {
  return PlanMotion(planner, MakeRobotModel(scenario), options, sample_rate, max_refinements,
                    max_repairs);
}

MotionPlan PlanMotion(const Planner& planner, const RobotModel& model,
                      const PlannerOptions& options, double sample_rate, int max_refinements,
                      int max_repairs) {
  MotionPlan out =
      PlanNodesAndMotion(planner, model, options, sample_rate, max_refinements, max_repairs);
  // Nodes that hold every constraint are no plan when the motion between them breaks one, nor
  // when it was stopped before its motion was checked.
  if (Planned(out.plan.status) && !out.plan.motion_violations.empty())
    out.plan.status = PlanStatus::kInfeasible;
  if (Planned(out.plan.status) && !out.plan.motion_checked) {
    out.plan.status = PlanStatus::kFailed;
    out.plan.solver.message += "; stopped before its motion was checked";
  }
  return out;
}

}  // namespace mcdpr
