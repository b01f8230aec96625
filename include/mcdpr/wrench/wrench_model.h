// SPDX-License-Identifier: BSD-3-Clause
// Wrench feasibility of one MCDPR configuration: cable geometry, tipping-limited tension
// intervals, the available wrench set, the capacity margin and a feasible tension vector.
//
// Configurations in the layout of model/configuration.h: the paper's state x_i (Eq. 10), the
// platform position and every base reference point O_bj, with each base's heading, at which its
// footprint is turned in the tipping conditions.
#pragma once

#include <vector>

#include "mcdpr/model/configuration.h"
#include "mcdpr/model/scenario.h"
#include "mcdpr/wrench/available_wrench_set.h"
#include "mcdpr/wrench/capacity_margin.h"
#include "mcdpr/wrench/tension_distribution.h"
#include "mcdpr/wrench/tipping.h"

namespace mcdpr {

struct CableReport {
  double length = 0;                                    // |A_j - P|, m
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // u_j, from P to A_j
  TensionInterval interval;                             // tension bounds tightened by tipping, N
  double worst_tipping_moment = 0;  // max over edges at the distributed tension (or hi), N m
  int worst_edge = -1;
};

struct PoseEvaluation {
  std::vector<CableReport> cables;
  AvailableWrenchSet aws;
  // mu, N. When some base tips whatever its tension (interval_empty), that cable is held at the
  // admissible tension nearest its tipping limit and mu is at most minus the tension gap left
  // (lo - hi, capped at tension_max - tension_min): finite and negative.
  CapacityMargin margin;
  TensionDistribution tension;
  bool interval_empty = false;  // some base tips whatever its cable tension
  // mu >= 0 and a tension vector exists: the pose is wrench feasible (Eq. 7-8).
  bool wrench_feasible() const { return !interval_empty && margin.value >= 0 && tension.feasible; }
};

// Scratch space for the allocation-free capacity margin; one per thread.
struct WrenchWorkspace {
  Eigen::Matrix3Xd u;
  Eigen::VectorXd lo, hi;
};

// Immutable wrench model of a robot and its required wrench set.
class WrenchModel {
 public:
  WrenchModel(const Robot& robot, const RequiredWrenchSet& rws);

  int num_cables() const { return static_cast<int>(tipping_.size()); }
  int state_size() const { return Config::Size(num_cables()); }
  const RequiredWrenchSet& rws() const { return rws_; }
  const TippingModel& tipping(int j) const { return tipping_[j]; }
  double exit_height(int j) const { return tipping_[j].exit_height; }
  double tension_min() const { return tension_min_; }
  double tension_max() const { return tension_max_; }

  WrenchWorkspace MakeWorkspace() const;

  // Everything about one configuration. Throws std::invalid_argument on a wrong state size.
  PoseEvaluation Evaluate(const Eigen::VectorXd& state) const;

  // mu alone, N, without heap allocation (the same value as Evaluate's).
  double CapacityMarginValue(const Eigen::VectorXd& state, WrenchWorkspace& ws) const;

 private:
  // Fills ws.u, ws.lo, ws.hi; returns false when some interval is empty (then collapsed, and
  // *gap is the largest tension gap).
  bool ComputeIntervals(const Eigen::VectorXd& state, WrenchWorkspace& ws,
                        std::vector<CableReport>* reports, double* gap) const;

  std::vector<TippingModel> tipping_;
  RequiredWrenchSet rws_;
  double tension_min_, tension_max_;
};

// The wrench model of a scenario: its robot, and its platform weight +- disturbance as RWS.
WrenchModel WrenchModelOf(const Scenario& scenario);

// The scenario's start configuration: task.start, every base's start and start_heading.
Eigen::VectorXd StartState(const Scenario& scenario);

// Cable j's exit point A_j in configuration x (layout above): above O_bj at its exit height, F0, m.
Eigen::Vector3d ExitPoint(const Robot& robot, const Eigen::VectorXd& x, int j);

}  // namespace mcdpr
