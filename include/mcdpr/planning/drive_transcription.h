// SPDX-License-Identifier: BSD-3-Clause
// The differential-drive transcription (docs/formulation.md), beyond the paper's Eqs. 9-19: the
// bases are unicycles driven by their two wheels, and the motion between the nodes is the one the
// NLP constrains, not a curve fitted afterwards.
//
// Variable sets (ifopt's named sets, one per base):
//   platform     per node i: P_i (3), V_i (3): the platform's cubic Hermite node spline
//   base <name>  per node i: x, y, theta, w_L, w_R, a_L, a_R: pose and wheel speeds and
//                accelerations, the wheels' cubic Hermite node spline
//   interior     per interior point of each interval: a whole configuration (model/configuration.h)
//   capacities   per point (nodes 2..N, then the interior points): tau_j, as in the paper
//   margins      per point: the epigraph of mu (its sum over the nodes is the paper's cost)
// Constraint blocks (each row touches one interval's two nodes, or one point):
//   platform_c2 / platform_end_acceleration  continuous platform acceleration, zero at both ends
//   platform_speed         |v_axis| <= max_speed at every instant (Bezier control points)
//   platform_interior      the interior points' platform on the spline
//   base_path              theta and (x, y) integrated from the wheels (drive_kinematics.h), to
//                          every interior point and to the next node
//   wheel_bounds           |w| <= max_wheel_speed, |a| <= max_wheel_acceleration and
//                          |v| <= max_speed (base) at every instant
//   cable_length, base_distance, clearance, tipping (at the base's heading), wrench_margin:
//                          the paper's pose constraints, at every point
// Costs: the paper's Eq. 13 at the nodes, plus a small wheel-acceleration effort that makes the
// headings of resting bases well defined.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "mcdpr/kinematics/drive_geometry.h"
#include "mcdpr/model/configuration.h"
#include "mcdpr/model/scenario.h"
#include "mcdpr/nlp/problem.h"
#include "mcdpr/planning/plan.h"
#include "mcdpr/planning/planner.h"
#include "mcdpr/planning/transcription.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

// Interior points per interval, at fractions 1/(K+1) .. K/(K+1): the sagitta bound of the
// clearances is taken over their spacing (docs/formulation.md); what breaks between the points
// elsewhere, the repairs hold at added check points (DriveLayout::checks).
inline constexpr int kDriveInteriorPoints = 1;
// How far inside their bounds the points keep each cable's length and each base on the floor, m:
// not a guarantee (the repairs give that), a head start. Without them the bundled scenarios'
// first solves break the cable length by 2.6 mm between the points and need two repairs, and
// the plans move to other optima that take longer (scenario 1: 2.9 s against 1.8 s; scenario 2:
// 368 iterations against 237) and, with the crossing cart, drive a base at full speed where
// MuJoCo leaves it 73 mm off its path (docs/formulation.md).
inline constexpr double kCableLengthMargin = 2e-3;
inline constexpr double kFloorMargin = 2e-3;
// Weight of the wheel-acceleration effort, per (rad/s^2)^2 s (TranscriptionSpec's default).
inline constexpr double kWheelEffortWeight = 1e-4;

struct DriveLayout {
  static constexpr bool kHeadingVariables = true;
  static constexpr int kPlatformPerNode = 6;  // P, V
  static constexpr int kBasePerNode = 7;      // x, y, theta, w_L, w_R, a_L, a_R
  enum Wheel { kLeftSpeed = 0, kRightSpeed = 1, kLeftAcceleration = 2, kRightAcceleration = 3 };

  int num_nodes = 0, num_bases = 0;
  int interior = kDriveInteriorPoints;  // points per interval
  double dt = 0;
  double first_dt = 0;    // length of interval 0 when it differs from dt (a replan's), s; 0: dt
  double start_time = 0;  // task time of node 0, s
  int platform = 0, interior_configs = 0, capacities = 0, margins = 0;  // set offsets
  std::vector<int> base_sets;                                           // one per base

  // Node variables.
  int Position(int i, int axis) const { return platform + i * kPlatformPerNode + axis; }
  int Velocity(int i, int axis) const { return platform + i * kPlatformPerNode + 3 + axis; }
  int Pose(int i, int j, int c) const { return base_sets[j] + i * kBasePerNode + c; }  // x y theta
  int WheelVar(int i, int j, Wheel w) const { return base_sets[j] + i * kBasePerNode + 3 + w; }

  // A point added inside interval k at fraction f of it, where the motion between the points
  // broke a constraint (motion_planning.h's refinement).
  struct CheckPoint {
    int interval = 0;
    double fraction = 0.5;
  };
  std::vector<CheckPoint> checks;  // after the uniform interior points, sorted by time

  // Points: q < N - 1 is node q + 1; then interval k's interior point m is N - 1 + k K + m; then
  // the check points.
  int num_uniform_points() const { return (num_nodes - 1) * (1 + interior); }
  int num_points() const { return num_uniform_points() + static_cast<int>(checks.size()); }
  int bases() const { return num_bases; }
  bool IsNode(int q) const { return q < num_nodes - 1; }
  bool IsCheck(int q) const { return q >= num_uniform_points(); }
  const CheckPoint& CheckOf(int q) const { return checks[q - num_uniform_points()]; }
  int InteriorPoint(int k, int m) const { return num_nodes - 1 + k * interior + m; }
  int IntervalOf(int q) const {
    return IsCheck(q) ? CheckOf(q).interval : (q - (num_nodes - 1)) / interior;
  }
  double Fraction(int m) const { return (m + 1.0) / (interior + 1); }
  double FractionOf(int q) const {
    return IsCheck(q) ? CheckOf(q).fraction : Fraction((q - (num_nodes - 1)) % interior);
  }
  double Length(int k) const { return k == 0 && first_dt > 0 ? first_dt : dt; }  // interval k
  double NodeTime(int i) const {                                                 // task time, s
    return start_time + (i == 0 ? 0.0 : Length(0) + (i - 1) * dt);
  }
  double PointTime(int q) const {  // task time, s
    if (IsNode(q)) return NodeTime(q + 1);
    const int k = IntervalOf(q);
    return NodeTime(k) + FractionOf(q) * Length(k);
  }
  int InteriorConfig(int q, int c) const {
    return interior_configs + (q - (num_nodes - 1)) * Config::Size(num_bases) + c;
  }
  int PlatformVar(int q, int axis) const {
    return IsNode(q) ? Position(q + 1, axis) : InteriorConfig(q, Config::Platform(axis));
  }
  int BaseVar(int q, int j, int axis) const {
    return IsNode(q) ? Pose(q + 1, j, axis) : InteriorConfig(q, Config::Base(j, axis));
  }
  int HeadingVar(int q, int j) const {
    return IsNode(q) ? Pose(q + 1, j, 2) : InteriorConfig(q, Config::Heading(j));
  }
  int CapacityVar(int q, int j) const { return capacities + q * num_bases + j; }
  int MarginVar(int q) const { return margins + q; }
  std::string PointName(int q) const;
};

// Builds the NLP of the task (spec: TaskSpec, with its tightening applied at every point of the
// intervals next to a node). Throws std::invalid_argument for more than kMaxPlannerBases bases.
std::unique_ptr<nlp::Problem> BuildDriveTranscription(const Scenario& scenario,
                                                      const WrenchModel& model,
                                                      const TranscriptionSpec& spec,
                                                      DriveLayout* layout);

// Whether a variable set or constraint block of the NLP has entries per point, so that check
// points (TranscriptionSpec's tightening.check_times) lengthen it at its end: what a repair's
// warm start extends (nlp/solver.h's ExtendedTo). The node and interval parts keep their size.
bool GrowsWithCheckPoints(const std::string& part);

// The starting point from node configurations (a routed guess or an earlier plan): headings
// along each base's path (forwards or backwards, whichever turns less), wheel speeds and
// accelerations by finite differences within their bounds, or `drive` where it is given (an
// earlier differential-drive plan); the interior points halfway; capacities and margins as in
// the paper's transcription.
void FillDriveInitialPoint(const Scenario& scenario, const WrenchModel& model,
                           const DriveLayout& layout, const std::vector<Eigen::VectorXd>& nodes,
                           const std::vector<DriveNode>& drive, std::span<double> x);

// The node configurations and rates held in a decision vector.
std::vector<Eigen::VectorXd> DriveNodesOf(const DriveLayout& layout, const double* x);
std::vector<DriveNode> DriveRatesOf(const DriveLayout& layout, const double* x);

}  // namespace mcdpr
