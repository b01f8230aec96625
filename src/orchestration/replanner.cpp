// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/orchestration/replanner.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "../common/buckets.h"
#include "../common/format.h"
#include "mcdpr/common/throw.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/nlp/parallel.h"
#include "mcdpr/planning/plan_check.h"
#include "mcdpr/planning/transcription.h"

namespace mcdpr {

struct Replanner::Solve {
  DriveLayout layout;  // its start_time: the replan's
  std::vector<double> x;
  Multipliers multipliers;
  // Every constraint row's key (RowKeys) -> its row.
  std::unordered_map<std::uint64_t, int> rows;
};

namespace {

using Clock = Replanner::Clock;

double Since(Clock::time_point begin) {
  return std::chrono::duration<double>(Clock::now() - begin).count();
}

// Weight of the distance to the revised motion, per m^2 (rad^2) and node: the horizon keeps to
// the motion wherever the obstacles let it.
constexpr double kTrackingWeight = 10.0;
// The wheel effort of a replan, per (rad/s^2)^2 s: a hundred times the plan's, so that a revision
// asks for wheel accelerations the wheels follow. On the bundled crossing example (replans every
// 0.5 s) base M4 was 14 cm off its revised path with the plan's 1e-4, 5.2 cm with 1e-3 and 6.7 mm
// with 1e-2 (docs/replanning.md).
constexpr double kReplanEffortWeight = 1e-2;

// How much wider than predicted an obstacle is kept from where the horizon ends, m, and for how
// long before that end, s: the revision then has room to come back onto the motion.
constexpr double kEndClearance = 0.3;
constexpr double kEndWindow = 1.0;

// The share of a replan's deadline left to its solve (the rest: the check of its motion).
constexpr double kSolveShare = 0.9;
// An unconverged iterate is taken only when its motion is continuous: the motion profile starts
// each interval at its node, so an equality row of the kinematics off by this much (m, rad, m/s
// or m/s^2) would be a jump of that size in the commanded path.
constexpr double kContinuityTolerance = 5e-3;
// The solve goes on past a check only when the NLP's largest residual is at most this fraction of
// the previous check's.
constexpr double kRoundProgress = 0.5;

// The shortest first interval of a horizon, in steps.
constexpr double kShortestFirst = 0.2;
// A horizon that ends the task needs this many intervals: over two, the platform's spline has per
// axis two free unknowns (node 1's position and velocity) for three conditions (the acceleration at
// node 0, its continuity at node 1, rest at the end), so its rows are dependent and, as the
// measured state is never exactly the plan's, inconsistent.
constexpr int kFewestIntervalsToEnd = 3;

// A measured wheel a little past its bound would make the start infeasible.
DriveState WithinWheelBounds(const Robot& robot, DriveState state) {
  for (int j = 0; j < robot.num_bases(); ++j) {
    const BaseSpec& b = robot.bases[j];
    WheelState& w = state.rates.wheels[j];
    w.left = std::clamp(w.left, -b.max_wheel_speed, b.max_wheel_speed);
    w.right = std::clamp(w.right, -b.max_wheel_speed, b.max_wheel_speed);
    w.left_acceleration =
        std::clamp(w.left_acceleration, -b.max_wheel_acceleration, b.max_wheel_acceleration);
    w.right_acceleration =
        std::clamp(w.right_acceleration, -b.max_wheel_acceleration, b.max_wheel_acceleration);
  }
  return state;
}

// How often the motion is checked between the horizon's points, s.
constexpr double kCheckStep = 0.05;

// A row is known by its block, the variables it touches and how many rows of that block touched
// the same variables before it: the same constraint in two horizons of the same task has the same
// key once the variables are mapped from one horizon to the other.
std::vector<std::uint64_t> RowKeys(const nlp::Problem& problem, const std::vector<int>* to_old) {
  const int m = problem.num_constraints(), nnz = problem.JacobianNonzeros();
  std::vector<int> rows(nnz), cols(nnz);
  problem.JacobianStructure(rows, cols);
  // Each row's variables, contiguous: row r's are vars[start[r], start[r + 1]).
  const detail::Buckets by_row = detail::BucketBy(rows, m);
  const std::vector<int>& start = by_row.start;
  std::vector<int> vars(nnz);
  for (int p = 0; p < nnz; ++p) {
    const int col = cols[by_row.order[p]];
    vars[p] = to_old ? (*to_old)[col] : col;
  }
  std::vector<std::uint64_t> keys(m);
  std::unordered_map<std::uint64_t, int> seen;
  seen.reserve(m);
  const nlp::Component* block = nullptr;
  std::uint64_t name_hash = 0;
  for (int r = 0; r < m; ++r) {
    int local = 0;
    const nlp::Component* of_row = &problem.ConstraintOfRow(r, &local);
    if (of_row != block) block = of_row, name_hash = std::hash<std::string>{}(block->name());
    std::uint64_t h = name_hash;
    std::sort(vars.begin() + start[r], vars.begin() + start[r + 1]);
    for (int q = start[r]; q < start[r + 1]; ++q)
      h = (h ^ static_cast<std::uint64_t>(vars[q] + 1)) * 0x100000001b3ULL;
    keys[r] = h * 31 + seen[h]++;
  }
  return keys;
}

// The variable of the old horizon that each variable of the new one continues: the node, interval
// or point at the same task time, or where there is none, the nearest (clamped to the old one's
// ends). `exact` tells which are the same in task time.
std::vector<int> VariableMap(const DriveLayout& old_l, const DriveLayout& new_l,
                             std::vector<bool>* exact) {
  const int p = new_l.num_bases, n_old = old_l.num_nodes, n_new = new_l.num_nodes;
  std::vector<int> map(new_l.margins + new_l.num_points(), -1);
  exact->assign(map.size(), false);
  std::vector<int> node(n_new);
  std::vector<bool> same(n_new);
  for (int i = 0; i < n_new; ++i) {
    const double t = new_l.NodeTime(i), first = old_l.NodeTime(1);
    const int j = t < first - 1e-9 ? 0 : 1 + static_cast<int>(std::lround((t - first) / old_l.dt));
    node[i] = std::clamp(j, 0, n_old - 1);
    same[i] = std::abs(old_l.NodeTime(node[i]) - t) < 1e-9;
  }
  const auto set = [&](int v, int old_v, bool is_same) {
    map[v] = old_v;
    (*exact)[v] = is_same;
  };
  for (int i = 0; i < n_new; ++i) {
    for (int c = 0; c < DriveLayout::kPlatformPerNode; ++c) {
      set(new_l.platform + i * DriveLayout::kPlatformPerNode + c,
          old_l.platform + node[i] * DriveLayout::kPlatformPerNode + c, same[i]);
    }
    for (int j = 0; j < p; ++j) {
      for (int c = 0; c < DriveLayout::kBasePerNode; ++c) {
        set(new_l.base_sets[j] + i * DriveLayout::kBasePerNode + c,
            old_l.base_sets[j] + node[i] * DriveLayout::kBasePerNode + c, same[i]);
      }
    }
  }
  for (int q = 0; q < new_l.num_points(); ++q) {
    int old_q = 0;
    bool is_same = false;
    if (new_l.IsNode(q)) {
      old_q = std::max(0, node[q + 1] - 1);
      is_same = same[q + 1] && node[q + 1] >= 1;
    } else {
      const int k = new_l.IntervalOf(q);
      const int m = q - new_l.InteriorPoint(k, 0);
      const int old_k = std::clamp(node[k + 1] - 1, 0, n_old - 2);
      is_same = same[k] && same[k + 1] && node[k + 1] == node[k] + 1;
      old_q = old_l.InteriorPoint(old_k, m);
      for (int c = 0; c < Config::Size(p); ++c)
        set(new_l.InteriorConfig(q, c), old_l.InteriorConfig(old_q, c), is_same);
    }
    for (int j = 0; j < p; ++j) set(new_l.CapacityVar(q, j), old_l.CapacityVar(old_q, j), is_same);
    set(new_l.MarginVar(q), old_l.MarginVar(old_q), is_same);
  }
  return map;
}

// How far x is from the NLP's rows: the largest residual of its equality rows, and of all rows.
struct Residuals {
  double equality = 0, any = 0;
};
Residuals ResidualsAt(const nlp::Problem& problem, std::span<const double> x) {
  const int m = problem.num_constraints();
  std::vector<double> g(m), lower(m), upper(m);
  problem.Constraints(x, g);
  problem.ConstraintBounds(lower, upper);
  Residuals out;
  for (int row = 0; row < m; ++row) {
    const double off = std::max({lower[row] - g[row], g[row] - upper[row], 0.0});
    out.any = std::max(out.any, off);
    if (lower[row] == upper[row]) out.equality = std::max(out.equality, off);
  }
  return out;
}

// The first constraint the motion breaks over (from, to], checked every kCheckStep against the
// scenario (its moving obstacles included, their cylinders against the cables too), or none.
std::optional<std::string> FirstViolation(const Scenario& s, const WrenchModel& model,
                                          const DriveMotion& motion, double from, double to,
                                          bool wrench_only = false) {
  const int p = s.robot.num_bases();
  const int count = std::max(1, static_cast<int>(std::ceil((to - from) / kCheckStep - 1e-9)));
  for (int k = 1; k <= count; ++k) {
    const double t = std::min(to, from + k * kCheckStep);
    const MotionSample m = motion.At(t);
    const std::string where = "t = " + detail::FormatNumber(t, 4) + " s";
    const int step = 1 + static_cast<int>(std::lround(t / s.task.dt));
    for (const Violation& v : CheckPose(s, model, m.x, where, step, t)) {
      const bool wrench = v.kind == ViolationKind::kTipping ||
                          v.kind == ViolationKind::kCapacityMargin ||
                          v.kind == ViolationKind::kTension;
      if (!wrench_only || wrench) return v.message;
    }
    if (wrench_only) continue;
    for (const MovingObstacle& o : s.environment.moving_obstacles) {
      const Obstacle here = ObstacleAt(o, t);
      for (int j = 0; j < p; ++j) {
        if (SegmentDepthInObstacle(m.x.head<3>(), ExitPoint(s.robot, m.x, j), here) > 0)
          return where + ": cable " + std::to_string(j + 1) + " passes through moving obstacle " +
                 o.name;
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::string ToString(ReplanOutcome outcome) {
  switch (outcome) {
    case ReplanOutcome::kReplanned:
      return "replanned";
    case ReplanOutcome::kKeptPrevious:
      return "kept_previous";
    case ReplanOutcome::kStopping:
      return "stopping";
  }
  return "stopping";
}

ValidationIssues ReplannerOptions::Validate() const {
  ValidationIssues out;
  const auto require = [&](bool ok, const char* path, const char* message) {
    if (!ok) out.push_back({path, message});
  };
  require(period_s > 0 && period_s <= 60, "period_s", "must be in (0, 60] s");
  require(horizon_s >= period_s && horizon_s <= 60, "horizon_s", "must be in [period, 60] s");
  require(deadline_s >= 0 && deadline_s <= 60, "deadline_s", "must be in [0, 60] s");
  require(max_iterations >= 1 && max_iterations <= 10000, "max_iterations", "must be in 1..10000");
  require(threads >= 0 && threads <= 1024, "threads", "must be in 0..1024");
  require(round_iterations >= 1 && round_iterations <= max_iterations, "round_iterations",
          "must be in 1..max_iterations");
  require(tolerance > 0 && tolerance < 1, "tolerance", "must be in (0, 1)");
  return out;
}

MovingObstacle ConstantVelocityPrediction(const MovingObstacle& observed, double t, double span) {
  MovingObstacle out = observed;
  const Eigen::Vector2d c = CenterAt(observed, t), v = VelocityAt(observed, t);
  out.path = {{t, c}, {t + span, c + span * v}};
  return out;
}

Replanner::Replanner(Scenario scenario, const Plan& plan, NlpSolver solver,
                     ReplannerOptions options)
    : scenario_(std::move(scenario)),
      model_(WrenchModelOf(scenario_)),
      keep_out_(std::make_shared<const StaticKeepOut>(MakeStaticKeepOut(scenario_))),
      solver_(std::move(solver)),
      options_(std::move(options)),
      motion_(DriveProfile(scenario_.robot, plan.nodes, plan.drive, plan.dt)) {
  if (const ValidationIssues bad = options_.Validate(); !bad.empty())
    throw std::invalid_argument("replanner: " + FirstIssue(bad));
  runner_ = nlp::ThreadedBlockRunner(nlp::ThreadsOrCores(options_.threads));
  // The horizon's nodes after its first are the plan's (its waypoints among them).
  step_ = plan.dt;
  for (const Waypoint& w : scenario_.task.waypoints)
    waypoints_.emplace_back((w.step - 1) * plan.dt, w.position);
}

Replanner::Horizon Replanner::HorizonAt(const Scenario& s, double time) const {
  Horizon h;
  const double end = motion_.duration();
  // Node 1 is the plan's first node at least a fifth of a step after `time` (a shorter first
  // interval would only stiffen the problem), the others follow it a step apart.
  h.next = std::ceil((time + kShortestFirst * step_) / step_ - 1e-9) * step_;
  h.first_dt = h.next - time;
  h.step = step_;
  h.intervals =
      1 +
      std::max(0, static_cast<int>(std::ceil((time + options_.horizon_s - h.next) / step_ - 1e-9)));
  // The horizon ends on the motion it revises: where that motion is itself in a predicted
  // obstacle's way, no revision can end there, so the horizon reaches on (up to twice its length)
  // to where the motion has kept clear of every obstacle, grown by kEndClearance, for a second.
  Scenario wider = s;
  for (MovingObstacle& o : wider.environment.moving_obstacles) o.radius += kEndClearance;
  const int longest = 2 * h.intervals;
  while (h.intervals < longest && h.NodeTime(h.intervals) < end - 1e-9 &&
         FirstViolation(wider, model_, motion_, h.NodeTime(h.intervals) - kEndWindow,
                        h.NodeTime(h.intervals))) {
    ++h.intervals;
  }
  h.to_end = h.NodeTime(h.intervals) >= end - 1e-9;
  if (h.to_end) h.intervals = 1 + static_cast<int>(std::lround((end - h.next) / step_));
  h.end = h.NodeTime(h.intervals);
  return h;
}

TranscriptionSpec Replanner::HorizonSpec(const Scenario& s, double time, const Horizon& h,
                                         const DriveState& start,
                                         std::vector<Eigen::VectorXd>* nodes,
                                         std::vector<DriveNode>* rates) const {
  TranscriptionSpec spec = TaskSpec(s);
  spec.num_nodes = h.intervals + 1;
  spec.dt = step_;
  spec.first_dt = h.first_dt;
  spec.start_time = time;
  spec.platform_fixed.clear();
  for (const auto& [t, position] : waypoints_) {
    if (t > h.next - 1e-9 && t <= h.end + 1e-9)
      spec.platform_fixed.emplace_back(1 + static_cast<int>(std::lround((t - h.next) / step_)),
                                       position);
  }
  spec.start = start.config;
  spec.start_motion = start;
  // The executed motion at the horizon's nodes: the reference to keep to and the initial point.
  for (int i = 0; i <= h.intervals; ++i) {
    const DriveState at = i == 0 ? start : motion_.StateAt(h.NodeTime(i));
    spec.reference.push_back(at.config);  // node 0's is fixed: the cost skips it
    nodes->push_back(at.config);
    rates->push_back(at.rates);
  }
  spec.weight_tracking = kTrackingWeight;
  spec.weight_wheel_effort = kReplanEffortWeight;
  spec.keep_out = keep_out_;
  if (!h.to_end) spec.end_motion = motion_.StateAt(h.end);
  return spec;
}

bool Replanner::WarmStart(const nlp::Problem& problem, const DriveLayout& layout,
                          std::span<double> x0, SolverOptions* o) const {
  if (!last_ || last_->layout.num_bases != layout.num_bases) return false;
  std::vector<bool> exact;
  const std::vector<int> map = VariableMap(last_->layout, layout, &exact);
  const int n = problem.num_variables(), m = problem.num_constraints();
  for (int v = layout.interior_configs; v < n; ++v) {
    if (exact[v]) x0[v] = last_->x[map[v]];
  }
  Multipliers warm;
  warm.lower.resize(n);
  warm.upper.resize(n);
  for (int v = 0; v < n; ++v) {
    warm.lower[v] = last_->multipliers.lower[map[v]];
    warm.upper[v] = last_->multipliers.upper[map[v]];
  }
  warm.constraints.assign(m, 0.0);
  const std::vector<std::uint64_t> keys = RowKeys(problem, &map);
  for (int row = 0; row < m; ++row) {
    const auto it = last_->rows.find(keys[row]);
    if (it != last_->rows.end()) warm.constraints[row] = last_->multipliers.constraints[it->second];
  }
  o->warm_multipliers = std::move(warm);
  // A warm start near the optimum: a small barrier parameter keeps it there (ahead of the
  // caller's options, which may override it).
  o->extra.insert(o->extra.begin(), {"mu_init", "1e-4"});
  return true;
}

bool Replanner::SolveHorizon(const Scenario& s, double time, const Horizon& h,
                             const DriveState& start, Clock::time_point begin, ReplanRecord* r) {
  std::vector<Eigen::VectorXd> nodes;
  std::vector<DriveNode> rates;
  const TranscriptionSpec spec = HorizonSpec(s, time, h, start, &nodes, &rates);
  auto shared = std::make_shared<Solve>();
  Solve& now = *shared;
  const std::unique_ptr<nlp::Problem> problem =
      BuildDriveTranscription(s, model_, spec, &now.layout);
  problem->set_block_runner(runner_);

  std::span<double> x0 = problem->initial_point();
  FillDriveInitialPoint(s, model_, now.layout, nodes, rates, x0);

  SolverOptions o;
  o.tolerance = options_.tolerance;
  o.constraint_tolerance = 1e-7;
  o.hessian = options_.hessian.value_or(Hessian::kExact);
  o.extra = options_.extra;
  o.memory = solver_memory_;
  r->warm_start = WarmStart(*problem, now.layout, x0, &o);
  // A real-time iteration: one solve whose iterate is checked every round_iterations iterations
  // (from the solver's iteration callback) and taken as soon as its motion is continuous and
  // passes the plan check. The solve goes on while each check at least halves the NLP's largest
  // residual (a horizon that cannot be met stalls instead of spending the whole budget), within
  // max_iterations and the deadline. Most replans are taken at their first check.
  struct Assessment {
    // The plan revised from `time` on by the iterate, if built.
    std::optional<DriveMotion> motion;
    Residuals residuals;
    std::optional<std::string> broken;  // what the motion breaks, if anything
  };
  // The revised motion is built only for an iterate whose motion is continuous.
  auto assess = [&](const double* x) {
    Assessment a;
    a.residuals = ResidualsAt(*problem, std::span(x, problem->num_variables()));
    if (a.residuals.equality > kContinuityTolerance) {
      a.broken = "the continuity of the motion between the nodes (an equality row off by " +
                 detail::FormatNumber(a.residuals.equality, 3) + ")";
      return a;
    }
    a.motion = motion_;
    a.motion->Override(time, DriveProfile(s.robot, DriveNodesOf(now.layout, x),
                                          DriveRatesOf(now.layout, x), step_, h.first_dt));
    a.broken = FirstViolation(s, model_, *a.motion, time, h.end);
    return a;
  };
  std::optional<Assessment> last;  // of the last iterate checked
  bool stalled = false;
  o.max_iterations = options_.max_iterations;
  // The solve stops in time for the check of its last iterate to fit in the deadline too (the
  // check takes a few milliseconds).
  if (options_.deadline_s > 0)
    o.time_limit_s = std::max(1e-3, kSolveShare * (options_.deadline_s - Since(begin)));
  o.keep_going = options_.keep_going;
  o.on_iteration = [&](const IterationInfo& it) {
    if (options_.keep_going && !options_.keep_going()) return false;
    if (it.iteration == 0 || it.iteration % options_.round_iterations != 0 || it.x.empty())
      return true;
    const double previous = last ? last->residuals.any : -1;
    last = assess(it.x.data());
    if (!last->broken) return false;
    stalled = previous >= 0 && last->residuals.any > kRoundProgress * previous;
    return !stalled;
  };
  const SolverResult result = solver_(*problem, o);
  // Stopped at a check (taken or stalled): the iterate is the last one checked.
  const bool at_check =
      last && result.status == SolverStatus::kInterrupted && (!last->broken || stalled);
  const bool usable = !result.x.empty() && (at_check || Converged(result.status) ||
                                            result.status == SolverStatus::kIterationLimit ||
                                            result.status == SolverStatus::kTimeLimit);
  if (usable && !at_check) last = assess(result.x.data());
  const bool late = options_.deadline_s > 0 && Since(begin) > options_.deadline_s;
  // A solve stopped at a check is recorded as a real-time iteration ends: at its iteration
  // limit.
  const SolverStatus status = at_check ? SolverStatus::kIterationLimit : result.status;
  bool solved = false;
  if (!usable) {
    r->reason = "the horizon solve ended " + ToString(result.status);
  } else if (last->broken || late) {
    r->reason = last->broken ? "the horizon solve ended " + ToString(status) +
                                   " on a motion that breaks " + *last->broken
                             : "the deadline passed";
  } else {
    motion_ = *std::move(last->motion);
    solved = true;
  }
  r->status = status;
  r->iterations = result.iterations;
  r->objective = result.objective;
  if (usable) {
    // An unconverged solve still starts the next one nearer its answer than the last taken.
    now.x = result.x;
    now.multipliers = result.multipliers;
    const std::vector<std::uint64_t> keys = RowKeys(*problem, nullptr);
    for (int row = 0; row < static_cast<int>(keys.size()); ++row) now.rows.emplace(keys[row], row);
    last_ = std::move(shared);
  }
  return solved;
}

void Replanner::FallBack(const Scenario& s, double time, const Horizon& h, const DriveState& start,
                         ReplanRecord* r) {
  // The executed motion is safe to keep while it stays clear until the next replan could still
  // stop the robot: over the period and a stop.
  DriveProfile stop = ControlledStop(s, start, step_ / 3);
  const double stop_end = time + stop.duration();
  const double safe_until = std::min(h.end, time + options_.period_s + stop.duration());
  if (!FirstViolation(s, model_, motion_, time, safe_until)) {
    r->outcome = ReplanOutcome::kKeptPrevious;
    return;
  }
  motion_.Override(time, std::move(stop), true);
  r->stop_keeps_wrench = !FirstViolation(s, model_, motion_, time, stop_end, true);
  r->outcome = ReplanOutcome::kStopping;
  last_.reset();
}

ReplanRecord Replanner::Replan(double time, const DriveState& measured,
                               const std::vector<MovingObstacle>& predicted) {
  const Clock::time_point begin = Clock::now();
  const int p = scenario_.robot.num_bases();
  MCDPR_THROW_UNLESS(std::isfinite(time) && time > last_time_ &&
                         measured.config.size() == Config::Size(p) &&
                         static_cast<int>(measured.rates.wheels.size()) == p,
                     time, last_time_, measured.config.size(), measured.rates.wheels.size());
  last_time_ = time;
  ReplanRecord r;
  r.time = time;
  if (motion_.stopped()) {
    r.outcome = ReplanOutcome::kStopping;
    r.reason = "the robot has stopped";
  } else {
    Scenario s = scenario_;
    s.environment.moving_obstacles = predicted;
    const Horizon h = HorizonAt(s, time);
    r.horizon_nodes = h.intervals + 1;
    const DriveState start = WithinWheelBounds(s.robot, measured);
    bool solved = false;
    if (h.to_end && h.intervals < kFewestIntervalsToEnd) {
      r.reason = "the task ends within " + std::to_string(h.intervals) +
                 (h.intervals == 1 ? " interval" : " intervals") +
                 ", too few to revise its motion from the measured state";
    } else {
      solved = SolveHorizon(s, time, h, start, begin, &r);
    }
    if (solved)
      r.outcome = ReplanOutcome::kReplanned;
    else
      FallBack(s, time, h, start, &r);
  }
  r.solve_time_s = Since(begin);
  return r;
}

}  // namespace mcdpr
