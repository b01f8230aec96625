// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/compare_csv.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace mcdpr::io {

std::string CompareCsv(const Robot& robot, const std::vector<ComparedPlan>& plans) {
  std::ostringstream s;
  s << std::setprecision(10);
  s << "planner,status,objective,sum_mu_N,min_mu_N,mean_mu_N,platform_path_m,base_path_total_m";
  for (const BaseSpec& b : robot.bases) s << "," << b.name << "_path_m";
  s << ",max_wheel_acceleration_rad_s2,iterations,repairs,wall_time_s\n";
  for (const ComparedPlan& c : plans) {
    const PlanMetrics& m = c.metrics;
    s << c.planner << "," << ToString(c.plan->status) << "," << c.plan->objective << ","
      << m.sum_margin << "," << m.min_margin << "," << m.mean_margin << "," << m.platform_length
      << "," << m.base_total;
    for (double l : m.base_length) s << "," << l;
    s << "," << c.max_wheel_acceleration << "," << c.plan->solver.iterations << ","
      << c.plan->repairs << "," << c.wall_time_s << "\n";
  }
  return s.str();
}

std::string PathLengthCsv(const Robot& robot, double dt, const std::vector<ComparedPlan>& plans) {
  std::ostringstream s;
  s << std::setprecision(10);
  s << "step,t_s";
  std::size_t rows = 0;
  for (const ComparedPlan& c : plans) {
    s << "," << c.planner << "_bases_m," << c.planner << "_platform_m";
    for (const BaseSpec& b : robot.bases) s << "," << c.planner << "_" << b.name << "_m";
    rows = std::max(rows, c.metrics.platform_distance.size());
  }
  s << "\n";
  for (std::size_t i = 0; i < rows; ++i) {
    s << i + 1 << "," << static_cast<double>(i) * dt;
    for (const ComparedPlan& c : plans) {
      const PlanMetrics& m = c.metrics;
      const std::size_t k = std::min(i, m.platform_distance.size() - 1);
      double total = 0;
      for (double d : m.base_distance[k]) total += d;
      s << "," << total << "," << m.platform_distance[k];
      for (double d : m.base_distance[k]) s << "," << d;
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace mcdpr::io
