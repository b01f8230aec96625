// SPDX-License-Identifier: BSD-3-Clause
// The greedy iterative planner of Rasheed, Long, Marquez-Gamez and Caro (CableCon 2019, the
// paper's reference [21]): the baseline the direct transcription is compared with in Fig. 5.
//
// The platform walks the straight segments through the waypoints (platform_path.h). At each step
// every base may move by one of a grid of candidate moves inside its speed box; the bases choose
// in turns (coordinate sweeps, base 1 first, until no base changes), each taking the move that
// minimises the step's term of Eq. (13), -k1 mu + k2 sum_j |b_j,i - b_j,i-1|^2, among the moves
// that keep every per-pose constraint of the planner (plan_check.h: cable lengths, base
// distances, clearances, floor, tipping, mu >= 0). While no move is admissible the least
// violating one is taken, and the plan is `infeasible` from that step on. A complete walk is
// `feasible`: it is a local choice at each step, never a converged optimum.
#pragma once

#include <optional>

#include "mcdpr/planning/planner.h"

namespace mcdpr {

// The most work a greedy walk is given, as N p^2: its steps times its candidate checks, which
// grow as the bases squared (each base's moves are checked against every other base). Measured
// on the 2-core machine of docs/benchmarks.md with scenario 1's 47 steps: 8 bases 5.1 s, 16
// bases 22 s (the bound); 50 bases would take minutes.
inline constexpr double kMaxGreedyWork = 47.0 * 16 * 16;

// The refusal of the scenario's greedy walk above kMaxGreedyWork, or none.
std::optional<Refusal> GreedyRefusal(const Scenario& scenario);

struct GreedySettings {
  // Candidate moves per axis of a base: `levels` values evenly spaced over
  // [-max_speed dt, max_speed dt] (odd, so that holding still is one of them): levels^2 moves.
  // A walk that gets stuck is walked again with two more levels, up to max_levels: finer moves
  // let a base slip along a wall the coarse ones bump into.
  int levels = 5;
  int max_levels = 11;
  int max_sweeps = 10;  // coordinate sweeps over the bases per step
};

class GreedyPlanner : public Planner {
 public:
  explicit GreedyPlanner(GreedySettings settings = {});
  std::string name() const override { return "greedy"; }
  using Planner::RefusalOf;
  using Planner::Solve;
  // GreedyRefusal.
  std::optional<Refusal> RefusalOf(const RobotModel& model) const override;
  // Honours options.tightening (speed scales, floor and clearance margins) and
  // options.on_iteration (once per step); the warm start and the solver options do not apply.
  Plan Solve(const RobotModel& model, const PlannerOptions& options) const override;

 private:
  GreedySettings settings_;
};

}  // namespace mcdpr
