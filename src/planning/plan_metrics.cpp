// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/plan_metrics.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace mcdpr {

PlanMetrics MeasurePlan(const Plan& plan, int p) {
  const std::size_t n = plan.nodes.size();
  if (n < 2 || plan.margins.size() != n) {
    throw std::invalid_argument("MeasurePlan: a plan needs at least two nodes with their margins");
  }
  PlanMetrics m;
  m.base_distance.assign(n, std::vector<double>(p, 0.0));
  m.platform_distance.assign(n, 0.0);
  m.min_margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::VectorXd d = plan.nodes[i] - plan.nodes[i - 1];
    m.platform_distance[i] = m.platform_distance[i - 1] + d.head<3>().norm();
    for (int j = 0; j < p; ++j) {
      m.base_distance[i][j] = m.base_distance[i - 1][j] + Config::BaseOf(d, j).norm();
    }
    m.min_margin = std::min(m.min_margin, plan.margins[i]);
    m.sum_margin += plan.margins[i];
  }
  m.base_length = m.base_distance.back();
  for (double l : m.base_length) m.base_total += l;
  m.platform_length = m.platform_distance.back();
  m.mean_margin = m.sum_margin / static_cast<double>(n - 1);
  return m;
}

}  // namespace mcdpr
