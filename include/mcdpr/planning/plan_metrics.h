// SPDX-License-Identifier: BSD-3-Clause
// Figures of merit of a plan, for comparing planners (Fig. 5 of the paper): distances travelled
// along the node polylines and capacity-margin statistics.
#pragma once

#include <vector>

#include "mcdpr/planning/plan.h"

namespace mcdpr {

struct PlanMetrics {
  // Cumulative distance travelled up to node i (node 1: 0), m: [node][base] and the platform.
  std::vector<std::vector<double>> base_distance;
  std::vector<double> platform_distance;
  std::vector<double> base_length;  // whole path of each base, m
  double base_total = 0;            // sum over the bases, m
  double platform_length = 0;       // m
  // mu over nodes 2..N (the nodes Eq. 13 sums over), N.
  double min_margin = 0, mean_margin = 0, sum_margin = 0;
};

// Metrics of a plan with at least two nodes (throws std::invalid_argument otherwise).
PlanMetrics MeasurePlan(const Plan& plan, int num_bases);

}  // namespace mcdpr
