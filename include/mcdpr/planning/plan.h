// SPDX-License-Identifier: BSD-3-Clause
// A planned trajectory: the N node states with their exact capacity margins and tensions, the
// status, and how the solver got there. Written as `mcdpr-plan/1` by mcdpr::io.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "mcdpr/kinematics/drive_state.h"
#include "mcdpr/model/scenario.h"
#include "mcdpr/nlp/solver.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

enum class PlanStatus {
  kOptimal,     // every constraint holds and the solver converged
  kFeasible,    // every constraint holds, the solver did not converge (limit reached)
  kInfeasible,  // some constraint stays violated: see Plan::violations (at the nodes) and, after
                // the motion check, Plan::motion_violations (between them)
  kFailed,      // the solver failed before a verdict
};

std::string ToString(PlanStatus status);

// Every constraint holds at the nodes (optimal or feasible).
inline bool Planned(PlanStatus status) {
  return status == PlanStatus::kOptimal || status == PlanStatus::kFeasible;
}

// What a violation breaks; ToString gives the name plan files use ("cable_length", ...).
enum class ViolationKind {
  kStart,
  kWaypoint,
  kSteps,
  kFloor,
  kPlatformZ,
  kCableLength,
  kBaseDistance,
  kClearance,
  kTipping,
  kCapacityMargin,
  kTension,
  kSpeed,
  kTracking,
  kCableCrossing,
  kTraction,
  kWheelAcceleration,
};
std::string ToString(ViolationKind kind);

// One broken constraint, with a message such as
// "waypoint P2 (step 32): cable 3 length 2.71 m > length_max 2.5 m".
struct Violation {
  int step = 0;  // 1-based node (the nearest node for a sample of the motion)
  ViolationKind kind = ViolationKind::kStart;
  double amount = 0;  // how far past the bound, in the constraint's unit
  std::string message;
  double time = -1;  // s, for a sample of the continuous motion; -1 at a node
  // The configuration component it bounds (Config::Platform(a), Config::Base(j, a); a constraint
  // on a whole base names its x component), -1 when it is about none in particular.
  int component = -1;
};

struct SolverSummary {
  std::string name;
  int iterations = 0;
  double wall_time_s = 0;
  std::string message;
  std::string linear_solver;  // of the main solve ("ldl", "mumps"; empty: none)
  // Why each solve of the plan (key poses included) that LDL refused was done again with MUMPS.
  std::vector<std::string> hand_overs;
};

// One start of a multi-start plan: how it was started and where its solve ended.
struct StartSummary {
  int index = 0;  // 0-based; start 0 is the single start's guess
  std::string initial_guess;
  PlanStatus status = PlanStatus::kFailed;
  double objective = 0;  // Eq. (13) with the exact margins
  int iterations = 0;
  double wall_time_s = 0;  // the start's guess and solve
};

struct Plan {
  std::string scenario;
  std::string planner;
  PlanStatus status = PlanStatus::kFailed;
  double dt = 0;
  std::vector<Eigen::VectorXd> nodes;  // all N configurations, node 1 first
  // Per node, for a plan of differential-drive bases whose motion the NLP constrained between
  // the nodes; empty for bases planned as points (the paper's formulation, the greedy planner),
  // whose motion is the spline through the nodes (motion_profile.h).
  std::vector<DriveNode> drive;
  std::vector<double> margins;            // exact mu per node, N (-inf: AWS empty)
  std::vector<Eigen::VectorXd> tensions;  // one feasible tension vector per node (empty if none)
  // Per node and base: the least drive-wheel friction that holds the base at its heading under
  // those tensions (wrench/traction.h; NaN where the node has no tension vector).
  std::vector<std::vector<double>> traction;
  double objective = 0;  // Eq. (13) over nodes 2..N with the exact margins
  SolverSummary solver;
  std::vector<Violation> violations;  // at the nodes
  // The task precheck (task_precheck.h) refused the task: no solve ran, `violations` are what
  // blocks it, and the nodes are an unsolved guess whose motion says nothing.
  bool refused = false;
  std::string initial_guess;  // how the solver was started
  // The continuous motion through the nodes (trajectory/motion_check.h), when it was checked:
  bool motion_checked = false;
  // The least capacity margin over the motion's samples after the start, N (the nodes' least is
  // PlanMetrics::min_margin): where the motion dips below its nodes, this is what the robot
  // holds. NaN until the motion is checked.
  double motion_min_margin = std::numeric_limits<double>::quiet_NaN();
  std::vector<Violation> motion_violations;  // constraints broken between the nodes (with time)
  std::vector<Violation> warnings;  // reported, not constraints (cables crossing furniture)
  int refinements = 0;              // times N was doubled to repair the motion
  int repairs = 0;                  // times the nodes were planned again with tightened bounds
  // The task times where the repairs added a point to the differential-drive NLP (s).
  std::vector<double> check_times;
  // Why the repairs stopped while the motion still breaks a constraint (empty otherwise).
  std::string repair_note;
  // Every start of the first solve, when it had several (the plan continues the best one).
  std::vector<StartSummary> starts;
  // The main solve's multipliers, for a warm start of the same NLP (not in the plan file).
  Multipliers multipliers;
};

// Eq. (13) at the nodes: -k1 sum_{i>=2} mu_i + k2 sum_{i>=2} sum_j |b_j,i - b_j,i-1|^2.
double Objective(const Scenario& scenario, const std::vector<Eigen::VectorXd>& nodes,
                 const std::vector<double>& margins);

// Fills nodes, margins, tensions, traction, objective and violations from node states.
Plan MakePlan(const Scenario& scenario, const WrenchModel& model,
              std::vector<Eigen::VectorXd> nodes);

// One warning per node and base whose traction exceeds the base's wheel_friction: the base would
// slide there (kind "traction", amount the excess).
std::vector<Violation> TractionWarnings(const Scenario& scenario, const Plan& plan);

}  // namespace mcdpr
