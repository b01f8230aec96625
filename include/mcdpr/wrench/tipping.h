// Tipping conditions of a wheeled base (Eq. 5-6) and the tension interval they leave each cable.
//
// For the footprint edge o of base j (from C_oj to C_(o+1)j, counter-clockwise), Eq. (5) splits
// into a constant gravity term and a term linear in the cable tension t_j:
//     m_oj(t_j) = a_oj + b_oj(u_j) t_j,   a_oj = -M_j g d_g,   b_oj = -u_z d_o + h (e_o x u)_z,
// where d_g and d_o are the distances of the centre of gravity and of O_bj inside the edge line,
// h is the exit height and e_o the edge direction. This equals Eq. (5) term by term because
// (c - p) x u = (c - a) x u when u is parallel to a - p. The base stays down while m_oj <= 0.
#pragma once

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

// Cable coefficient b_o of edge o for the cable direction u (F0): m_o = a_o + b_o t.
// With kWorstCase it is the largest b_o over all headings of the base, so the condition holds
// whatever the heading: b_o = -u_z d_o + h |u_xy|.
template <class T>
T TippingCableCoefficient(const TippingModel& model, const TippingEdge& edge, const ad::V3<T>& u) {
  using std::sqrt;
  T vertical = -u.z * edge.inner_distance;
  if (model.heading == TippingHeading::kWorstCase) {
    return vertical + model.exit_height * sqrt(u.x * u.x + u.y * u.y);
  }
  return vertical + model.exit_height * (edge.direction.x() * u.y - edge.direction.y() * u.x);
}

// The tension interval [lo, hi] of one cable allowed by its bounds and its base's tipping edges.
struct TensionInterval {
  double lo = 0;
  double hi = 0;
  int limiting_edge_hi = -1;  // edge that lowered hi below tension_max, or -1
  int limiting_edge_lo = -1;  // edge that raised lo above tension_min, or -1
  bool empty() const { return lo > hi; }
};

TensionInterval EffectiveTensionInterval(const TippingModel& model, const Eigen::Vector3d& u,
                                         double tension_min, double tension_max);

// Largest tipping moment over the edges of the base for tension t along u, N m (<= 0: stable).
double WorstTippingMoment(const TippingModel& model, const Eigen::Vector3d& u, double tension,
                          int* edge = nullptr);

}  // namespace mcdpr
