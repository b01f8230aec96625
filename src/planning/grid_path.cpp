// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/grid_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace mcdpr {

OccupancyGrid::OccupancyGrid(const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max,
                             std::vector<KeepOutRegion> regions, double resolution, double margin)
    : min_(floor_min), resolution_(resolution), regions_(std::move(regions)), margin_(margin) {
  nx_ = std::max(1, static_cast<int>(std::ceil((floor_max.x() - floor_min.x()) / resolution)));
  ny_ = std::max(1, static_cast<int>(std::ceil((floor_max.y() - floor_min.y()) / resolution)));
  free_.assign(static_cast<std::size_t>(nx_) * ny_, 1);
  // Each region blocks cells inside its bounding box only (rho < 1 + margin lies within the
  // semi-axes scaled by 1 + margin): the cost is the regions' area, not cells x regions.
  const auto cell = [&](double v, double lo, int n) {
    return std::clamp(static_cast<int>(std::floor((v - lo) / resolution_)), 0, n - 1);
  };
  for (const KeepOutRegion& r : regions_) {
    const Eigen::Vector2d half = r.semi_axes * (1.0 + margin_);
    const int x0 = cell(r.center.x() - half.x(), min_.x(), nx_);
    const int x1 = cell(r.center.x() + half.x(), min_.x(), nx_);
    const int y0 = cell(r.center.y() - half.y(), min_.y(), ny_);
    const int y1 = cell(r.center.y() + half.y(), min_.y(), ny_);
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        const Eigen::Vector2d q = Center(ix, iy);
        if (r.Radius(q.x(), q.y()) < 1.0 + margin_) free_[Index(ix, iy)] = 0;
      }
    }
  }
}

Eigen::Vector2d OccupancyGrid::Center(int ix, int iy) const {
  return min_ + resolution_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

bool OccupancyGrid::Free(const Eigen::Vector2d& q) const {
  for (const KeepOutRegion& r : regions_) {
    if (r.Radius(q.x(), q.y()) < 1.0 + margin_) return false;
  }
  return true;
}

bool OccupancyGrid::SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * resolution_))));
  for (int k = 0; k <= steps; ++k) {
    if (!Free(a + (b - a) * (static_cast<double>(k) / steps))) return false;
  }
  return true;
}

int OccupancyGrid::NearestFreeCell(const Eigen::Vector2d& q) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      if (!free_[Index(ix, iy)]) continue;
      const double d = (Center(ix, iy) - q).squaredNorm();
      if (d < best_d) best_d = d, best = Index(ix, iy);
    }
  }
  return best;
}

std::optional<std::vector<Eigen::Vector2d>> OccupancyGrid::ShortestPath(
    const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const int source = NearestFreeCell(a), target = NearestFreeCell(b);
  if (source < 0 || target < 0) return std::nullopt;
  std::vector<double> dist(free_.size(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(free_.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[source] = 0;
  open.push({0, source});
  while (!open.empty()) {
    const auto [d, cell] = open.top();
    open.pop();
    if (d > dist[cell]) continue;
    if (cell == target) break;
    const int cx = cell % nx_, cy = cell / nx_;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
        const int next = Index(x, y);
        if (!free_[next]) continue;
        const double nd = d + resolution_ * std::hypot(dx, dy);
        if (nd < dist[next]) {
          dist[next] = nd;
          parent[next] = cell;
          open.push({nd, next});
        }
      }
    }
  }
  if (!std::isfinite(dist[target])) return std::nullopt;
  std::vector<Eigen::Vector2d> cells;
  for (int c = target; c >= 0; c = parent[c]) cells.push_back(Center(c % nx_, c / nx_));
  std::reverse(cells.begin(), cells.end());
  // Line-of-sight shortening, greedily from each kept point to the farthest visible one.
  std::vector<Eigen::Vector2d> path = {a};
  std::size_t k = 0;
  while (k + 1 < cells.size()) {
    std::size_t far = k + 1;
    for (std::size_t m = cells.size() - 1; m > k + 1; --m) {
      if (SegmentFree(cells[k], cells[m])) {
        far = m;
        break;
      }
    }
    path.push_back(cells[far]);
    k = far;
  }
  path.push_back(b);
  return path;
}

std::vector<Eigen::Vector2d> ResampleByArcLength(const std::vector<Eigen::Vector2d>& path,
                                                 int count) {
  std::vector<double> s = {0};
  for (std::size_t i = 1; i < path.size(); ++i)
    s.push_back(s.back() + (path[i] - path[i - 1]).norm());
  std::vector<Eigen::Vector2d> out;
  std::size_t seg = 1;
  for (int k = 0; k < count; ++k) {
    const double target = s.back() * k / (count - 1);
    while (seg + 1 < path.size() && s[seg] < target) ++seg;
    const double len = s[seg] - s[seg - 1];
    const double t = len > 0 ? (target - s[seg - 1]) / len : 0.0;
    out.push_back(path.size() == 1 ? path[0] : path[seg - 1] + t * (path[seg] - path[seg - 1]));
  }
  return out;
}

}  // namespace mcdpr
