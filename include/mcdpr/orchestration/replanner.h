// SPDX-License-Identifier: BSD-3-Clause
// Receding-horizon replanning of a differential-drive plan around moving obstacles (the paper's
// future work, Section V): every period, from the robot's measured state, the differential-drive
// transcription (drive_transcription.h) of the next `horizon` seconds is solved again against the
// obstacles' current predictions, on a grid of `grid_step()` seconds that holds every waypoint's
// time and every replan's. Its first node is the measured state (velocities and accelerations
// included: the motion stays C1 in the wheel speeds and C2 in the platform), its last is the
// current motion's state at the horizon's end (the rest of the task then goes on as planned), or
// the task's end at rest. Each solve is warm-started from the previous one shifted by the period,
// its multipliers included, has its iterate checked every few IPOPT iterations (taken as soon as
// its motion is continuous and passes the plan check) and runs within a wall-clock deadline.
//
// When the solve gives no motion that passes the plan check in time, the replanner falls back:
//   1. to the current motion, if it still keeps clear of the predicted obstacles (and every
//      other constraint) until the next replan could still stop the robot (over the period and a
//      stop), so that the next replan, warm-started from this one's last iterate, tries again;
//   2. otherwise to a controlled stop: every wheel and the platform brought to rest within their
//      speed and acceleration bounds, the robot then resting for good; the record says whether
//      the stop keeps the tension and tipping constraints (mu >= 0) all along.
//
// Thread safety: one Replanner per thread (it keeps the last solve).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/nlp/solver.h"
#include "mcdpr/planning/drive_transcription.h"
#include "mcdpr/planning/plan.h"
#include "mcdpr/trajectory/controlled_stop.h"
#include "mcdpr/trajectory/drive_motion.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

enum class ReplanOutcome {
  kReplanned,     // the horizon was solved: the motion follows it
  kKeptPrevious,  // the solve failed or ran out of time; the current motion is still clear
  kStopping,      // neither: the robot brakes to rest
};
std::string ToString(ReplanOutcome outcome);  // "replanned", "kept_previous", "stopping"

struct ReplannerOptions {
  double period_s = 0.5;   // time between replans, s
  double horizon_s = 3.0;  // s, rounded up to the grid
  // Wall-clock budget of one replan, s (0: none, and the closed loop is then deterministic).
  // Below the period, so that a replan is done before the next one is due.
  double deadline_s = 0.4;
  // IPOPT iterations of one replan: its iterate is checked every `round_iterations` iterations
  // (a round) and taken as soon as it passes the plan check, unconverged or not (a real-time
  // iteration), so that most replans take one round and a hard one (an obstacle just seen in the
  // way) takes more within max_iterations and the deadline. docs/replanning.md has the
  // measurements behind 4.
  int round_iterations = 4;
  int max_iterations = 100;
  // IPOPT tol of the horizon solve: its cost is the distance to the plan, whose optimality
  // matters little; feasibility is held to 1e-7 and the motion checked independently.
  double tolerance = 1e-3;
  // Threads one replan evaluates its NLP's blocks on (constraints, Jacobian, Hessian), 0: the
  // cores available. The replans do not depend on it, bit for bit.
  int threads = 0;
  // Empty: the exact Hessian (a warm-started solve converges in a few Newton steps).
  std::optional<Hessian> hessian;
  std::vector<std::pair<std::string, std::string>> extra;  // further solver options
  // Asked after every iteration of a solve; false stops it (Ctrl-C), and the replan falls back.
  std::function<bool()> keep_going;

  ValidationIssues Validate() const;  // each option out of its range, named by its field
};

struct ReplanRecord {
  double time = 0;  // task time of the replan, s
  ReplanOutcome outcome = ReplanOutcome::kReplanned;
  SolverStatus status = SolverStatus::kFailed;  // of the horizon solve (none: kFailed)
  int iterations = 0;
  double solve_time_s = 0;  // wall clock of the whole replan, s
  double objective = 0;     // of the horizon solve
  bool warm_start = false;  // started from the previous solve's point and multipliers
  int horizon_nodes = 0;
  // Why the solve was not taken (empty when replanned), and for a stop whether it keeps
  // mu >= 0 (tensions and tipping) at every sample.
  std::string reason;
  bool stop_keeps_wrench = true;
};

// The obstacle as seen at time t and predicted at constant velocity (its velocity then) until
// t + span: what a tracker that measures an obstacle's position and velocity predicts.
MovingObstacle ConstantVelocityPrediction(const MovingObstacle& observed, double t, double span);

class Replanner {
 public:
  // plan: a differential-drive plan of `scenario` (non-empty Plan::drive). Throws
  // std::invalid_argument for a plan without rates or invalid options.
  Replanner(Scenario scenario, const Plan& plan, NlpSolver solver, ReplannerOptions options = {});

  // A replan at task time `time` (after the last replan) from the
  // measured state (accelerations that are not measured: the commanded ones,
  // motion().StateAt(time)), against the moving obstacles' predicted paths (in task time; they
  // replace the scenario's). The motion() is revised from `time` on.
  ReplanRecord Replan(double time, const DriveState& measured,
                      const std::vector<MovingObstacle>& predicted);

  const DriveMotion& motion() const { return motion_; }
  double grid_step() const { return step_; }  // the plan's dt, s

  struct Solve;  // a horizon solve, kept for the next warm start (replanner.cpp)
  using Clock = std::chrono::steady_clock;

 private:
  // The steps of a replan.
  struct Horizon {
    double next = 0;      // task time of node 1, s
    double first_dt = 0;  // of interval 0, s
    double step = 0;      // of the others, s
    int intervals = 0;
    bool to_end = false;                                            // the horizon ends the task
    double end = 0;                                                 // task time of its last node, s
    double NodeTime(int i) const { return next + (i - 1) * step; }  // i >= 1
  };
  Horizon HorizonAt(const Scenario& s, double time) const;
  TranscriptionSpec HorizonSpec(const Scenario& s, double time, const Horizon& h,
                                const DriveState& start, std::vector<Eigen::VectorXd>* nodes,
                                std::vector<DriveNode>* rates) const;
  // Starts from the last solve where its variables and rows continue; false when there is none.
  bool WarmStart(const nlp::Problem& problem, const DriveLayout& layout, std::span<double> x0,
                 SolverOptions* o) const;
  // True when the revised motion is taken (then motion() follows it).
  bool SolveHorizon(const Scenario& s, double time, const Horizon& h, const DriveState& start,
                    Clock::time_point begin, ReplanRecord* r);
  // Keeps the motion while it stays clear, else brakes to rest.
  void FallBack(const Scenario& s, double time, const Horizon& h, const DriveState& start,
                ReplanRecord* r);

  Scenario scenario_;
  WrenchModel model_;
  std::shared_ptr<const StaticKeepOut> keep_out_;  // the tables' and obstacles', built once
  NlpSolver solver_;
  // The horizon solves' structure repeats from one replan to the next: the solver analyses it
  // once.
  std::shared_ptr<SolverMemory> solver_memory_ = std::make_shared<SolverMemory>();
  ReplannerOptions options_;
  nlp::BlockRunner runner_;  // of options_.threads, kept from one replan to the next
  DriveMotion motion_;
  double step_ = 0;                                            // the plan's dt, s
  std::vector<std::pair<double, Eigen::Vector3d>> waypoints_;  // task time -> platform position
  std::shared_ptr<const Solve> last_;
  double last_time_ = -1;
};

}  // namespace mcdpr
