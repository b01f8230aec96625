// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/wrench/traction.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mcdpr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The wheel loads (N1, N2) at the vertices of the load polytope {N >= 0 : sum N = load,
// sum x N = moment_x, sum y N = moment_y} over the contacts (the footprint, then the two
// wheels). A vertex has at most three loaded contacts, so every triple is tried; the polygon of
// the wheel loads that some share allows is the convex hull of these points.
std::vector<Eigen::Vector2d> WheelLoadVertices(const std::vector<Eigen::Vector2d>& contacts,
                                               double load, double moment_x, double moment_y) {
  const int n = static_cast<int>(contacts.size()), wheel = n - 2;
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector3d rhs(load, moment_x, moment_y);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        Eigen::Matrix3d a;
        a << 1, 1, 1, contacts[i].x(), contacts[j].x(), contacts[k].x(), contacts[i].y(),
            contacts[j].y(), contacts[k].y();
        if (std::abs(a.determinant()) < 1e-12) continue;  // collinear contacts
        const Eigen::Vector3d share = a.partialPivLu().solve(rhs);
        if (share.minCoeff() < -1e-9 * std::max(1.0, load)) continue;
        Eigen::Vector2d wheels(0, 0);
        const int idx[3] = {i, j, k};
        for (int q = 0; q < 3; ++q) {
          if (idx[q] >= wheel) wheels[idx[q] - wheel] = std::max(0.0, share[q]);
        }
        out.push_back(wheels);
      }
    }
  }
  return out;
}

// Largest t with t * need <= some point of the hull of `points`, componentwise: the maximum is on
// an edge of the hull, so it is the best over every point and every pair of points.
double LargestScale(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& need) {
  const auto scale = [&need](const Eigen::Vector2d& p) {
    double t = kInf;
    for (int c = 0; c < 2; ++c) {
      if (need[c] > 0) t = std::min(t, p[c] / need[c]);
    }
    return t;
  };
  double best = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    best = std::max(best, scale(points[i]));
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      // min of two functions linear in the weight w of the segment: its maximum is at an end
      // or where the two cross.
      const Eigen::Vector2d p = points[i], q = points[j];
      if (need[0] > 0 && need[1] > 0) {
        const double a0 = q[0] / need[0], a1 = p[0] / need[0];
        const double b0 = q[1] / need[1], b1 = p[1] / need[1];
        const double slope = (a1 - a0) - (b1 - b0);
        if (std::abs(slope) > 1e-15) {
          const double w = (b0 - a0) / slope;
          if (w > 0 && w < 1) best = std::max(best, scale(q + w * (p - q)));
        }
      }
    }
  }
  return best;
}

// Golden-section search of a function of one variable on [lo, hi] after a scan of `samples`
// points (the scan keeps it from a local minimum of a function that is not unimodal).
template <class F>
double Minimise(F f, double lo, double hi, int samples, double* argmin) {
  double best_x = lo, best = f(lo);
  for (int k = 1; k <= samples; ++k) {
    const double x = lo + (hi - lo) * k / samples;
    if (const double v = f(x); v < best) {
      best = v;
      best_x = x;
    }
  }
  const double step = (hi - lo) / samples;
  double a = std::max(lo, best_x - step), b = std::min(hi, best_x + step);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  for (int it = 0; it < 60 && b - a > 1e-12 * std::max(1.0, std::abs(a)); ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  for (const auto& [x, v] : {std::pair{c, fc}, std::pair{d, fd}}) {
    if (v < best) best = v, best_x = x;
  }
  if (argmin != nullptr) *argmin = best_x;
  return best;
}

}  // namespace

TractionRequirement LeastWheelFriction(const BaseSpec& base, double gravity, double heading,
                                       const Eigen::Vector3d& cable_force) {
  TractionRequirement out;
  out.heading = heading;
  // The cable force in the base frame.
  const double c = std::cos(heading), s = std::sin(heading);
  const double fx = c * cable_force.x() + s * cable_force.y();
  const double fy = -s * cable_force.x() + c * cable_force.y();
  const double weight = base.mass * gravity;
  // Vertical balance, and the moments about the base frame's x and y axes at the floor.
  const double load = weight - cable_force.z();
  const double moment_x = base.cog.x() * weight + base.exit_height * fx;
  const double moment_y = base.cog.y() * weight + base.exit_height * fy;
  std::vector<Eigen::Vector2d> contacts = base.footprint;
  contacts.emplace_back(0.0, base.wheel_separation / 2);
  contacts.emplace_back(0.0, -base.wheel_separation / 2);
  const std::vector<Eigen::Vector2d> shares = WheelLoadVertices(contacts, load, moment_x, moment_y);
  if (shares.empty()) {
    out.friction = kInf;
    return out;
  }
  // No yaw moment with both wheels on the y axis: their x forces are equal, -fx/2 each; their y
  // forces a and -fy - a share the rest. `force(a)`: the horizontal force each wheel must carry.
  const auto force = [&](double a) {
    return Eigen::Vector2d(std::hypot(fx / 2, a), std::hypot(fx / 2, fy + a));
  };
  const auto friction = [&](double a) {
    const Eigen::Vector2d need = force(a);
    if (need.maxCoeff() == 0) return 0.0;
    const double t = LargestScale(shares, need);
    return t > 0 ? 1 / t : kInf;
  };
  double a = 0;
  out.friction = Minimise(friction, std::min(0.0, -fy), std::max(0.0, -fy), 32, &a);
  // The wheel loads at the optimum: the wheel forces over the friction found.
  if (std::isfinite(out.friction) && out.friction > 0) out.wheel_load = force(a) / out.friction;
  return out;
}

TractionRequirement LeastWheelFrictionOverHeadings(const BaseSpec& base, double gravity,
                                                   const Eigen::Vector3d& cable_force) {
  const auto friction = [&](double heading) {
    return LeastWheelFriction(base, gravity, heading, cable_force).friction;
  };
  double heading = 0;
  Minimise(friction, -M_PI, M_PI, 180, &heading);
  return LeastWheelFriction(base, gravity, heading, cable_force);
}

std::vector<BaseTraction> TractionOf(const Robot& robot, const Eigen::VectorXd& x,
                                     const PoseEvaluation& e) {
  std::vector<BaseTraction> out;
  if (!e.tension.feasible) return out;
  for (std::size_t j = 0; j < e.cables.size(); ++j) {
    // The cable pulls its base toward the platform: along -u_j.
    const Eigen::Vector3d force = -e.tension.tensions[j] * e.cables[j].direction;
    const int base = static_cast<int>(j);
    out.push_back(
        {LeastWheelFriction(robot.bases[j], robot.gravity, x[Config::Heading(base)], force),
         LeastWheelFrictionOverHeadings(robot.bases[j], robot.gravity, force)});
  }
  return out;
}

}  // namespace mcdpr
