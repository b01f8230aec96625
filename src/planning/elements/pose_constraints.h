// SPDX-License-Identifier: BSD-3-Clause
// Internal: what both transcriptions assemble alike: their preconditions, the keep-out regions,
// and the paper's pose constraints at every point of a layout.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "clearance_elements.h"
#include "margin_elements.h"
#include "mcdpr/model/configuration.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/nlp/problem.h"
#include "mcdpr/planning/keep_out_region.h"
#include "mcdpr/planning/transcription.h"
#include "pose_elements.h"

namespace mcdpr::detail {

// The spec's static keep-out regions (shared, not copied), or the scenario's built here.
inline std::shared_ptr<const StaticKeepOut> KeepOutOf(const Scenario& s,
                                                      const TranscriptionSpec& spec) {
  return spec.keep_out ? spec.keep_out
                       : std::make_shared<const StaticKeepOut>(MakeStaticKeepOut(s));
}

// The scenario without the moving obstacles that cannot reach the robot (CanReachTheRobot):
// their rows would be slack at every point whatever the motion, and only change the NLP. A copy
// only when one is left out.
class WithReachableObstacles {
 public:
  explicit WithReachableObstacles(const Scenario& s) : original_(s) {
    const auto unreachable = [&](const MovingObstacle& o) {
      return !CanReachTheRobot(o, s.robot, s.environment);
    };
    const std::vector<MovingObstacle>& moving = s.environment.moving_obstacles;
    if (std::none_of(moving.begin(), moving.end(), unreachable)) return;
    copy_ = s;
    std::erase_if(copy_->environment.moving_obstacles, unreachable);
  }
  const Scenario& get() const { return copy_ ? *copy_ : original_; }

 private:
  const Scenario& original_;
  std::optional<Scenario> copy_;
};

// The preconditions both transcriptions share: 3 to kMaxPlannerBases bases, and a tightening of
// one entry per node where it has any. Throws std::invalid_argument naming the offending size.
inline void CheckTranscriptionInput(int p, const TranscriptionSpec& spec) {
  if (p < 3 || p > kMaxPlannerBases) {
    throw std::invalid_argument("the planner supports 3 to " + std::to_string(kMaxPlannerBases) +
                                " bases (the scenario has " + std::to_string(p) + ")");
  }
  const Tightening& tight = spec.tightening;
  for (const auto* per_node : {&tight.speed_scale, &tight.bound_margin, &tight.clearance_margin}) {
    if (!per_node->empty() && static_cast<int>(per_node->size()) != spec.num_nodes) {
      throw std::invalid_argument("tightening: one entry per node expected, got " +
                                  std::to_string(per_node->size()) + " for " +
                                  std::to_string(spec.num_nodes) + " nodes");
    }
  }
}

// The bounds of configuration component k (model/configuration.h) at a node: the floor for a
// base's x and y, `inside` m within it, and platform_z for the platform's height, narrowed by
// the tightening's bound_margin at that node (at most to their midpoint).
inline std::pair<double, double> ComponentBounds(const Scenario& s, const Tightening& tight,
                                                 int node, int k, double inside) {
  const Environment& env = s.environment;
  const int j = Config::BaseOfComponent(k);
  const int axis = j < 0 ? k : k - Config::Base(j);
  double low = (axis < 2 ? env.floor_min[axis] : s.planner.platform_z_min) + inside;
  double high = (axis < 2 ? env.floor_max[axis] : s.planner.platform_z_max) - inside;
  if (!tight.bound_margin.empty()) {
    const double margin = std::min(tight.bound_margin[node][k], 0.5 * (high - low));
    low += margin;
    high -= margin;
  }
  return {low, high};
}

// The capacity margin of every point of the layout non-negative, and each cable's capacity
// within the tension bounds (Eq. 19).
template <PointLayout L>
void BoundWrenchVariables(nlp::Problem& problem, const Scenario& s, const L& layout) {
  for (int q = 0; q < layout.num_points(); ++q) {
    problem.SetBounds(layout.MarginVar(q), 0.0, nlp::kInfinity);
    for (int j = 0; j < layout.bases(); ++j) {
      problem.SetBounds(layout.CapacityVar(q, j), s.robot.cables.tension_min,
                        s.robot.cables.tension_max);
    }
  }
}

// The headings of a configuration's bases, for a layout without heading variables.
inline std::vector<HeadingDirection<double>> FixedHeadings(const Eigen::VectorXd& config, int p) {
  std::vector<HeadingDirection<double>> out;
  for (int j = 0; j < p; ++j) out.push_back(DirectionOf(config[Config::Heading(j)]));
  return out;
}

// The moving_clearance block of a layout whose points have times (PointTime), with
// margin(q, j, m) m of extra distance; nothing when the scenario has no moving obstacle.
template <PointLayout L, class Margin>
void AddMovingClearance(nlp::Problem& problem, const Scenario& s, const L& layout,
                        Margin&& margin) {
  const Environment& env = s.environment;
  if (env.moving_obstacles.empty()) return;
  MovingClearanceElement<L> e;
  e.layout = layout;
  for (const MovingObstacle& o : env.moving_obstacles) e.names.push_back(o.name);
  for (int q = 0; q < layout.num_points(); ++q) {
    for (const MovingObstacle& o : env.moving_obstacles)
      e.center.push_back(CenterAt(o, layout.PointTime(q)));
  }
  for (const BaseSpec& b : s.robot.bases) {
    for (const MovingObstacle& o : env.moving_obstacles)
      e.radius.push_back(o.radius + Inflation(b, env));
  }
  for (int k = 0; k < e.num_elements(); ++k) {
    const double r = e.radius[e.Base(k) * e.obstacles() + e.Obstacle(k)];
    const double grown = 1.0 + margin(e.Point(k), e.Base(k), e.Obstacle(k)) / r;
    e.lower.push_back(grown * grown);
  }
  problem.AddConstraint(Block("moving_clearance", std::move(e)));
}

// How far inside their bounds the points hold two of the pose constraints, m.
struct PoseMargins {
  double cable_length = 0;
  double base_distance = 0;
};

// The paper's pose constraints at every point of the layout (Eqs. 5-8, 16-18): cable_length and
// base_distance (margins.* m inside their bounds), clearance (with clearance_margin(point, base)
// m of extra distance; omitted when there is nothing to clear), tipping and wrench_margin.
template <PointLayout L, class ClearanceMargin>
void AddPoseConstraints(nlp::Problem& problem, const Scenario& s, const WrenchModel& model,
                        const L& layout, const StaticKeepOut& keep_out,
                        const std::vector<HeadingDirection<double>>& fixed_headings,
                        const PoseMargins& margins, ClearanceMargin&& clearance_margin) {
  const int p = s.robot.num_bases();
  CableLengthElement<L> cable;
  cable.layout = layout;
  for (int j = 0; j < p; ++j) cable.exit_height.push_back(s.robot.bases[j].exit_height);
  cable.length_min = s.robot.cables.length_min + margins.cable_length;
  cable.length_max = s.robot.cables.length_max - margins.cable_length;
  problem.AddConstraint(Block("cable_length", std::move(cable)));

  BaseDistanceElement<L> distance{layout, {}, s.robot.min_base_distance + margins.base_distance};
  for (int h = 0; h < p; ++h) {
    for (int j = h + 1; j < p; ++j) distance.pairs.emplace_back(h, j);
  }
  problem.AddConstraint(Block("base_distance", std::move(distance)));

  ClearanceElement<L> clearance;
  clearance.layout = layout;
  bool any_region = false;
  for (int j = 0; j < p; ++j) {
    clearance.regions.push_back(keep_out.bases[j]);
    any_region = any_region || !clearance.regions.back().empty();
  }
  clearance.lower.assign(clearance.num_elements(), 1.0);
  {
    // rho grows by distance / semi-axis away from a region, so a margin over the smallest
    // semi-axis is at least that margin in distance from every region.
    std::vector<double> smallest(p, nlp::kInfinity);
    for (int j = 0; j < p; ++j) {
      for (const KeepOutRegion& r : clearance.regions[j])
        smallest[j] = std::min(smallest[j], r.semi_axes.minCoeff());
    }
    for (int e = 0; e < clearance.num_elements(); ++e) {
      const int j = clearance.Base(e);
      clearance.lower[e] += clearance_margin(clearance.Point(e), j) / smallest[j];
    }
  }
  if (any_region) problem.AddConstraint(Block("clearance", std::move(clearance)));

  TippingElement<L> tipping{layout, {}, fixed_headings, {}};
  for (int j = 0; j < p; ++j) {
    tipping.tipping.push_back(model.tipping(j));
    for (int o = 0; o < static_cast<int>(model.tipping(j).edges.size()); ++o) {
      tipping.base_edge.emplace_back(j, o);
    }
  }
  problem.AddConstraint(Block("tipping", std::move(tipping)));
  problem.AddConstraint(WrenchBlockFor(layout, model));
}

}  // namespace mcdpr::detail
