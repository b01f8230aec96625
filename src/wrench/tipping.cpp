// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/wrench/tipping.h"

#include <cassert>
#include <limits>

namespace mcdpr {

TippingModel MakeTippingModel(const BaseSpec& base, double gravity, TippingHeading heading) {
  TippingModel model;
  model.exit_height = base.exit_height;
  model.heading = heading;
  const int n = static_cast<int>(base.footprint.size());
  assert(n >= 3);
  const Eigen::Vector2d cog = base.cog.head<2>();
  for (int o = 0; o < n; ++o) {
    const Eigen::Vector2d& c = base.footprint[o];
    const Eigen::Vector2d e = (base.footprint[(o + 1) % n] - c).normalized();
    // Signed distance of a point q to the left of the edge line: e x (q - c).
    auto inside = [&](const Eigen::Vector2d& q) {
      const Eigen::Vector2d d = q - c;
      return e.x() * d.y() - e.y() * d.x();
    };
    TippingEdge edge;
    edge.direction = e;
    edge.inner_distance = inside(Eigen::Vector2d::Zero());
    edge.gravity_moment = -base.mass * gravity * inside(cog);
    model.edges.push_back(edge);
  }
  return model;
}

TensionInterval EffectiveTensionInterval(const TippingModel& model, const Eigen::Vector3d& u,
                                         double heading, double tension_min, double tension_max) {
  // Below this |b| the cable cannot move the edge's moment: the edge only checks its gravity term.
  constexpr double kTiny = 1e-14;
  TensionInterval interval{tension_min, tension_max, -1, -1};
  const ad::V3<double> uv(u.x(), u.y(), u.z());
  const HeadingDirection<double> facing = DirectionOf(heading);
  for (int o = 0; o < static_cast<int>(model.edges.size()); ++o) {
    const TippingEdge& edge = model.edges[o];
    const double a = edge.gravity_moment;
    const double b = TippingCableCoefficient(model, edge, uv, facing);
    if (b > kTiny) {
      const double limit = -a / b;
      if (limit < interval.hi) {
        interval.hi = limit;
        interval.limiting_edge_hi = o;
      }
    } else if (b < -kTiny) {
      const double limit = -a / b;
      if (limit > interval.lo) {
        interval.lo = limit;
        interval.limiting_edge_lo = o;
      }
    } else if (a > 0) {
      // The base tips by its own weight and this cable cannot hold it about this edge.
      interval.lo = std::numeric_limits<double>::infinity();
      interval.limiting_edge_lo = o;
    }
  }
  return interval;
}

double WorstTippingMoment(const TippingModel& model, const Eigen::Vector3d& u, double heading,
                          double tension, int* edge) {
  const ad::V3<double> uv(u.x(), u.y(), u.z());
  const HeadingDirection<double> facing = DirectionOf(heading);
  double worst = -std::numeric_limits<double>::infinity();
  for (int o = 0; o < static_cast<int>(model.edges.size()); ++o) {
    const TippingEdge& e = model.edges[o];
    const double moment =
        e.gravity_moment + TippingCableCoefficient(model, e, uv, facing) * tension;
    if (moment > worst) {
      worst = moment;
      if (edge) *edge = o;
    }
  }
  return worst;
}

}  // namespace mcdpr
