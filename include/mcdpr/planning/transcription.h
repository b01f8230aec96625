// SPDX-License-Identifier: BSD-3-Clause
// The direct-transcription NLP of Section III.A, assembled from named blocks:
//   euler            x_i - x_{i-1} - dt xdot_i = 0                         (Eq. 11-12, 15)
//   cable_length     length_min <= |A_j - p_i| <= length_max                (Eq. 16)
//   base_distance    |b_h - b_j|^2 >= d_min^2                                (Eq. 17)
//   clearance        rho_region(b_j) >= 1 for every inflated table/obstacle (Eq. 18)
//   tipping          a_o + b_o(u_j) tau_j <= 0 for every footprint edge     (Eq. 5-6)
//   wrench_margin    s_facet,vertex(p, b, tau) - mu_i >= 0                  (Eq. 7-8)
//   cost margin      -k1 sum mu_i                                            (Eq. 13)
//   cost base_motion k2 sum |b_j,i - b_j,i-1|^2 = k2 dt^2 sum |bdot_j,i|^2   (Eq. 13 via Eq. 11)
// Waypoints (Eq. 14), the floor, platform_z and max_speed (Eq. 19), and mu_i >= 0 are bounds.
// docs/formulation.md gives the derivation and the smoothing of the facet offsets.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/nlp/problem.h"
#include "mcdpr/planning/keep_out_region.h"
#include "mcdpr/planning/planner.h"
#include "mcdpr/planning/transcription_layout.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

// Width of the smooth positive part in the facet offsets (dimensionless, on n.u in [-1, 1]);
// the NLP's margin is below the exact mu by at most eps/2 * sum_j (tau_j - tension_min).
inline constexpr double kFacetSmoothing = 1e-3;

// Largest number of bases the transcription is compiled for (the wrench block is specialised).
inline constexpr int kMaxPlannerBases = 8;

struct TranscriptionSpec {
  int num_nodes = 0;      // N
  double dt = 0;          // s
  Eigen::VectorXd start;  // configuration of node 0 (its headings are kept at every node)
  std::vector<std::pair<int, Eigen::Vector3d>> platform_fixed;  // node -> platform position
  double max_speed_platform = 0;  // m/s per axis (may be nlp::kInfinity)
  double max_speed_base = 0;
  double weight_margin = 0;       // k1
  double weight_base_motion = 0;  // k2
  Tightening tightening;          // per-node bounds tighter than the task's
  // The differential-drive formulation only (a replan's, orchestration/replanner.h): the motion at
  // node 0 (default: at rest at `start`) and at node N-1 (default: at rest, its configuration
  // free), and the task time of node 0, s, the clock of the moving obstacles.
  std::optional<DriveState> start_motion, end_motion;
  double start_time = 0;
  double first_dt = 0;  // the first interval's length when it is not dt, s (0: dt)
  // With one configuration per node: the cost is weight_tracking times the squared distance of
  // the platform and the bases to it at every node (plus the wheel effort), instead of Eq. 13.
  std::vector<Eigen::VectorXd> reference;
  double weight_tracking = 0;  // per m^2 (rad^2 for a heading) and node
  // The wheel-acceleration effort, per (rad/s^2)^2 s (drive_transcription.h's kWheelEffortWeight).
  double weight_wheel_effort = 1e-4;
  // The scenario's static keep-out regions (MakeStaticKeepOut), built by the transcription when
  // null.
  std::shared_ptr<const StaticKeepOut> keep_out;
};

// The spec of the scenario's own task.
TranscriptionSpec TaskSpec(const Scenario& scenario);

// Builds the NLP. Throws std::invalid_argument for more than kMaxPlannerBases bases.
std::unique_ptr<nlp::Problem> BuildTranscription(const Scenario& scenario, const WrenchModel& model,
                                                 const TranscriptionSpec& spec,
                                                 TranscriptionLayout* layout);

// Writes node states into the decision vector (velocities from the Euler differences,
// capacities at their tipping limits, margins at the smoothed facet minimum, kept >= 0).
void FillInitialPoint(const Scenario& scenario, const WrenchModel& model,
                      const TranscriptionLayout& layout, const std::vector<Eigen::VectorXd>& nodes,
                      double dt, std::span<double> x);

// A point's capacities (p of them, contiguous: at their tipping limits) and margin (the smoothed
// facet minimum, kept >= 0) for configuration `config`.
void FillWrenchGuess(const Scenario& scenario, const WrenchModel& model,
                     const Eigen::VectorXd& config, double* capacities, double* margin);

// The node configurations held in a decision vector, with the headings of `start`.
std::vector<Eigen::VectorXd> NodesOf(const TranscriptionLayout& layout, const double* x,
                                     const Eigen::VectorXd& start);

}  // namespace mcdpr
