// SPDX-License-Identifier: BSD-3-Clause
// Tipping conditions of a wheeled base (Eq. 5-6) and the tension interval they leave each cable.
//
// For the footprint edge o of base j (from C_oj to C_(o+1)j, counter-clockwise), Eq. (5) splits
// into a constant gravity term and a term linear in the cable tension t_j:
//     m_oj(t_j) = a_oj + b_oj(u_j) t_j,   a_oj = -M_j g d_g,   b_oj = -u_z d_o + h (e_o x u)_z,
// where d_g and d_o are the distances of the centre of gravity and of O_bj inside the edge line,
// h is the exit height and e_o the edge direction. This equals Eq. (5) term by term because
// (c - p) x u = (c - a) x u when u is parallel to a - p. The base stays down while m_oj <= 0.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "mcdpr/autodiff/jet.h"
#include "mcdpr/autodiff/vec3.h"
#include "mcdpr/model/scenario.h"

namespace mcdpr {

// Edge data of one footprint edge, in the base frame.
struct TippingEdge {
  Eigen::Vector2d direction;  // unit e_o
  double inner_distance = 0;  // d_o: distance from O_bj to the edge line, positive inside, m
  double gravity_moment = 0;  // a_o: moment of the base weight about the edge, N m (<= 0 if stable)
};

struct TippingModel {
  std::vector<TippingEdge> edges;
  double exit_height = 0;
  TippingHeading heading = TippingHeading::kFixed;
};

// Precomputes the tipping edges of a base. Precondition: footprint counter-clockwise, >= 3 points.
TippingModel MakeTippingModel(const BaseSpec& base, double gravity, TippingHeading heading);

// The heading of a base as its unit direction (cos theta, sin theta) in F0: the footprint, its
// edges and the centre of gravity turn with the base about O_bj.
template <class T>
struct HeadingDirection {
  T c = T(1.0), s = T(0.0);
};
template <class T>
HeadingDirection<T> DirectionOf(const T& heading) {
  using std::cos;
  using std::sin;
  return {cos(heading), sin(heading)};
}

// Edge o's direction e_o (x, y in F0) turned by the base heading.
template <class T>
std::array<T, 2> TurnedEdgeDirection(const TippingEdge& edge, const HeadingDirection<T>& heading) {
  return {heading.c * edge.direction.x() - heading.s * edge.direction.y(),
          heading.s * edge.direction.x() + heading.c * edge.direction.y()};
}

// Cable coefficient b_o of edge o for the cable direction u (F0) and the base heading:
// m_o = a_o + b_o t, with the edge direction e_o turned by the heading (a_o and d_o do not change
// when the base turns). With kWorstCase it is the largest b_o over all headings of the base, so
// the condition holds whatever the heading: b_o = -u_z d_o + h |u_xy|.
template <class T>
T TippingCableCoefficient(const TippingModel& model, const TippingEdge& edge, const ad::V3<T>& u,
                          const HeadingDirection<T>& heading) {
  using std::sqrt;
  T vertical = -u.z * edge.inner_distance;
  if (model.heading == TippingHeading::kWorstCase) {
    return vertical + model.exit_height * sqrt(u.x * u.x + u.y * u.y);
  }
  const auto [ex, ey] = TurnedEdgeDirection(edge, heading);
  return vertical + model.exit_height * (ex * u.y - ey * u.x);
}

// The tension interval [lo, hi] of one cable allowed by its bounds and its base's tipping edges.
struct TensionInterval {
  double lo = 0;
  double hi = 0;
  int limiting_edge_hi = -1;  // edge that lowered hi below tension_max, or -1
  int limiting_edge_lo = -1;  // edge that raised lo above tension_min, or -1
  bool empty() const { return lo > hi; }
};

// heading: the base's, rad (F0).
TensionInterval EffectiveTensionInterval(const TippingModel& model, const Eigen::Vector3d& u,
                                         double heading, double tension_min, double tension_max);

// Largest tipping moment over the edges of the base at `heading` (rad) for tension t along u,
// N m (<= 0: stable).
double WorstTippingMoment(const TippingModel& model, const Eigen::Vector3d& u, double heading,
                          double tension, int* edge = nullptr);

}  // namespace mcdpr
