// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/transcription.h"

#include <algorithm>
#include <stdexcept>

#include "elements/paper_elements.h"
#include "elements/pose_constraints.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/wrench/differentiable.h"

namespace mcdpr {
namespace {

using detail::BaseMotionCostElement;
using detail::Block;
using detail::EulerElement;
using Layout = TranscriptionLayout;

}  // namespace

TranscriptionSpec TaskSpec(const Scenario& s) {
  TranscriptionSpec spec;
  spec.num_nodes = s.task.steps;
  spec.dt = s.task.dt;
  spec.start = StartState(s);
  for (const Waypoint& w : s.task.waypoints)
    spec.platform_fixed.emplace_back(w.step - 1, w.position);
  spec.max_speed_platform = s.planner.max_speed_platform;
  spec.max_speed_base = s.planner.max_speed_base;
  spec.weight_margin = s.planner.weight_capacity_margin;
  spec.weight_base_motion = s.planner.weight_base_motion;
  return spec;
}

std::unique_ptr<nlp::Problem> BuildTranscription(const Scenario& scenario, const WrenchModel& model,
                                                 const TranscriptionSpec& spec,
                                                 TranscriptionLayout* layout_out) {
  const detail::WithReachableObstacles reachable(scenario);
  const Scenario& s = reachable.get();
  const int p = s.robot.num_bases();
  const int n = spec.num_nodes;
  detail::CheckTranscriptionInput(p, spec);
  const Tightening& tight = spec.tightening;
  auto problem = std::make_unique<nlp::Problem>();
  TranscriptionLayout layout;
  layout.num_nodes = n;
  layout.num_bases = p;
  layout.dt = spec.dt;
  const int size = layout.state_size();
  layout.states = problem->AddVariables("states", n * size);
  layout.velocities = problem->AddVariables("velocities", (n - 1) * size);
  layout.margins = problem->AddVariables("margins", n - 1);
  layout.capacities = problem->AddVariables("capacities", (n - 1) * p);

  // Bounds (Eq. 14, 19): the start is fixed, then floor, platform height, speeds, waypoints.
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < size; ++c) {
      const int v = layout.State(i, c);
      const int k = TranscriptionLayout::ConfigComponent(c);
      if (i == 0) {
        problem->Fix(v, spec.start[k]);
        continue;
      }
      const auto [low, high] = detail::ComponentBounds(s, tight, i, k, 0.0);
      problem->SetBounds(v, low, high);
    }
    if (i == 0) continue;
    for (int c = 0; c < size; ++c) {
      double vmax = c < 3 ? spec.max_speed_platform : spec.max_speed_base;
      if (!tight.speed_scale.empty())
        vmax *= tight.speed_scale[i][TranscriptionLayout::ConfigComponent(c)];
      problem->SetBounds(layout.Velocity(i, c), -vmax, vmax);
    }
  }
  detail::BoundWrenchVariables(*problem, s, layout);
  for (const auto& [node, position] : spec.platform_fixed) {
    for (int a = 0; a < 3; ++a) problem->Fix(layout.Platform(node, a), position[a]);
  }

  problem->AddConstraint(Block("euler", EulerElement{layout, spec.dt}));

  detail::AddPoseConstraints(
      *problem, s, model, layout, *detail::KeepOutOf(s, spec), detail::FixedHeadings(spec.start, p),
      {}, [&](int q, int j) {
        return tight.clearance_margin.empty() ? 0.0 : tight.clearance_margin[q + 1][j];
      });
  detail::AddMovingClearance(*problem, s, layout, [&](int q, int j, int) {
    return tight.clearance_margin.empty() ? 0.0 : tight.clearance_margin[q + 1][j];
  });

  problem->AddCost(Block("margin",
                         detail::MarginCostElement<Layout>{layout, n - 1, spec.weight_margin},
                         nlp::Sum::kYes));
  BaseMotionCostElement motion;
  motion.layout = layout;
  motion.weight = spec.weight_base_motion;
  motion.dt = spec.dt;
  problem->AddCost(Block("base_motion", std::move(motion), nlp::Sum::kYes));

  if (layout_out) *layout_out = layout;
  return problem;
}

void FillInitialPoint(const Scenario& s, const WrenchModel& model,
                      const TranscriptionLayout& layout, const std::vector<Eigen::VectorXd>& nodes,
                      double dt, std::span<double> x) {
  const int size = layout.state_size();
  for (int i = 0; i < layout.num_nodes; ++i) {
    for (int c = 0; c < size; ++c)
      x[layout.State(i, c)] = nodes[i][TranscriptionLayout::ConfigComponent(c)];
    if (i == 0) continue;
    for (int c = 0; c < size; ++c) {
      const int k = TranscriptionLayout::ConfigComponent(c);
      x[layout.Velocity(i, c)] = (nodes[i][k] - nodes[i - 1][k]) / dt;
    }
    // The bases keep their start headings (the paper's state has none).
    Eigen::VectorXd config = nodes[i];
    for (int j = 0; j < layout.num_bases; ++j)
      config[Config::Heading(j)] = nodes[0][Config::Heading(j)];
    FillWrenchGuess(s, model, config, &x[layout.Capacity(i, 0)], &x[layout.Margin(i)]);
  }
}

void FillWrenchGuess(const Scenario& s, const WrenchModel& model, const Eigen::VectorXd& config,
                     double* capacities, double* margin) {
  const PoseEvaluation e = model.Evaluate(config);
  for (int j = 0; j < model.num_cables(); ++j) {
    capacities[j] =
        std::clamp(e.cables[j].interval.hi, s.robot.cables.tension_min, s.robot.cables.tension_max);
  }
  double mu = e.interval_empty ? std::numeric_limits<double>::infinity() : e.margin.value;
  // The smoothed facets are at most eps/2 per cable below the exact ones.
  mu -= 0.5 * kFacetSmoothing * model.num_cables() * s.robot.cables.tension_max;
  *margin = std::max(0.0, std::isfinite(mu) ? mu : 0.0);
}

std::vector<Eigen::VectorXd> NodesOf(const TranscriptionLayout& layout, const double* x,
                                     const Eigen::VectorXd& start) {
  std::vector<Eigen::VectorXd> nodes(layout.num_nodes, start);
  for (int i = 0; i < layout.num_nodes; ++i) {
    for (int c = 0; c < layout.state_size(); ++c)
      nodes[i][TranscriptionLayout::ConfigComponent(c)] = x[layout.State(i, c)];
  }
  return nodes;
}

}  // namespace mcdpr
