#include "mcdpr/model/geometry.h"

#include <limits>
#include <string>

namespace mcdpr {

double DistanceToRectangle(const Eigen::Vector2d& q, const Eigen::Vector2d& center,
                           const Eigen::Vector2d& size) {
  const Eigen::Vector2d outside =
      ((q - center).cwiseAbs() - 0.5 * size).cwiseMax(Eigen::Vector2d::Zero());
  return outside.norm();
}

double Inflation(const BaseSpec& base, const Environment& env) {
  return base.radius + env.safety_margin;
}

double InflatedClearance(const Eigen::Vector2d& q, double inflation, const Environment& env,
                         int* nearest) {
  double best = std::numeric_limits<double>::infinity();
  int index = 0;
  auto consider = [&](double clearance) {
    if (clearance < best) {
      best = clearance;
      if (nearest) *nearest = index;
    }
    ++index;
  };
  for (const Table& t : env.tables) consider(DistanceToRectangle(q, t.center, t.size) - inflation);
  for (const Obstacle& o : env.obstacles) consider((q - o.center).norm() - o.radius - inflation);
  return best;
}

std::string ObstacleName(const Environment& env, int index) {
  const int tables = static_cast<int>(env.tables.size());
  if (index < 0) return "none";
  if (index < tables) return "table " + env.tables[index].name;
  return "obstacle " + env.obstacles[index - tables].name;
}

}  // namespace mcdpr
