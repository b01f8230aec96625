// SPDX-License-Identifier: BSD-3-Clause
// Internal: the pose constraints on the cables and the bases at each point (Eqs. 5-6, 16, 17).
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "mcdpr/wrench/cable.h"
#include "mcdpr/wrench/tipping.h"
#include "point_layout.h"

namespace mcdpr::detail {

// Cable length |A_j - p| (Eq. 16).
template <PointLayout L>
struct CableLengthElement : PerPointBase<L> {
  using PerPointBase<L>::layout, PerPointBase<L>::Point, PerPointBase<L>::Base;
  static constexpr int kVars = 5;
  std::vector<double> exit_height;
  double length_min, length_max;
  int rows_per_element() const { return 1; }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 3; ++a) index[a] = layout.PlatformVar(Point(e), a);
    for (int a = 0; a < 2; ++a) index[3 + a] = layout.BaseVar(Point(e), Base(e), a);
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = length_min, *hi = length_max; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    out[0] = MakeCable(ad::V3<T>(v[0], v[1], v[2]), v[3], v[4], exit_height[Base(e)]).length;
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": cable " + std::to_string(Base(e) + 1) + " length";
  }
};

// Tipping about one footprint edge with the capacity tau_j: a_o + b_o(u_j, theta_j) tau_j <= 0
// (Eq. 5-6), the footprint turned by the base's heading (a variable, or fixed per base).
template <PointLayout L>
struct TippingElement {
  static constexpr int kVars = L::kHeadingVariables ? 7 : 6;
  L layout;
  std::vector<TippingModel> tipping;
  std::vector<HeadingDirection<double>> heading;  // per base, where headings are not variables
  std::vector<std::pair<int, int>> base_edge;     // (base, edge) of each element within a point
  int per_point() const { return static_cast<int>(base_edge.size()); }
  int num_elements() const { return layout.num_points() * per_point(); }
  int rows_per_element() const { return 1; }
  int Point(int e) const { return e / per_point(); }
  const std::pair<int, int>& Which(int e) const { return base_edge[e % base_edge.size()]; }
  void Variables(int e, int* index) const {
    const int j = Which(e).first;
    for (int a = 0; a < 3; ++a) index[a] = layout.PlatformVar(Point(e), a);
    for (int a = 0; a < 2; ++a) index[3 + a] = layout.BaseVar(Point(e), j, a);
    index[5] = layout.CapacityVar(Point(e), j);
    if constexpr (L::kHeadingVariables) index[6] = layout.HeadingVar(Point(e), j);
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = -nlp::kInfinity, *hi = 0; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    const auto [j, o] = Which(e);
    const TippingModel& model = tipping[j];
    const ad::V3<T> u = MakeCable(ad::V3<T>(v[0], v[1], v[2]), v[3], v[4], model.exit_height).u;
    out[0] = model.edges[o].gravity_moment +
             TippingCableCoefficient(model, model.edges[o], u, Facing(j, v)) * v[5];
  }
  // Base j's heading: its variable, or the fixed one.
  template <class T>
  HeadingDirection<T> Facing(int j, const T* v) const {
    if constexpr (L::kHeadingVariables) {
      return DirectionOf(v[6]);
    } else {
      return {T(heading[j].c), T(heading[j].s)};
    }
  }
  // The row is a + b(u, theta) tau with u the cable's direction (of the platform's and the base's
  // 5 variables), linear in tau: its Hessian is tau d2 b plus the cross terms of tau with db.
  // b is differentiated on those 5 alone (ad::Jet2<5>, where ad::Jet2<7> of Evaluate carries all 7
  // through every operation), and in theta by its closed form: b = -u_z d + h (e_x u_y - e_y u_x)
  // with e the edge turned by theta, so b_theta = -h (e_x u_x + e_y u_y) and
  // b_theta,theta = -(b + u_z d).
  void WeightedHessian(int e, const double* v, const double* w,
                       Eigen::Matrix<double, kVars, kVars>* hessian) const {
    using J5 = ad::Jet2<5>;
    const auto [j, o] = Which(e);
    const TippingModel& model = tipping[j];
    const TippingEdge& edge = model.edges[o];
    const ad::V3<J5> u =
        MakeCable(ad::V3<J5>(J5::Variable(v[0], 0), J5::Variable(v[1], 1), J5::Variable(v[2], 2)),
                  J5::Variable(v[3], 3), J5::Variable(v[4], 4), model.exit_height)
            .u;
    const HeadingDirection<double> turn = Facing(j, v);
    const J5 b = TippingCableCoefficient(model, edge, u, HeadingDirection<J5>{turn.c, turn.s});
    const double tau = v[5];
    hessian->setZero();
    for (int r = 0; r < 5; ++r) {
      for (int c = 0; c <= r; ++c)
        (*hessian)(r, c) = (*hessian)(c, r) = w[0] * tau * b.Hessian(r, c);
      (*hessian)(5, r) = (*hessian)(r, 5) = w[0] * b.g[r];
    }
    // A worst-case coefficient does not depend on the heading.
    if constexpr (L::kHeadingVariables) {
      if (model.heading == TippingHeading::kWorstCase) return;
      const auto [ex, ey] = TurnedEdgeDirection(edge, turn);
      const J5 b_theta = (u.x * ex + u.y * ey) * (-model.exit_height);
      for (int r = 0; r < 5; ++r) (*hessian)(6, r) = (*hessian)(r, 6) = w[0] * tau * b_theta.g[r];
      (*hessian)(6, 5) = (*hessian)(5, 6) = w[0] * b_theta.a;
      (*hessian)(6, 6) = -w[0] * tau * (b.a + u.z.a * edge.inner_distance);
    }
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": base " + std::to_string(Which(e).first + 1) +
           " tipping about edge " + std::to_string(Which(e).second + 1);
  }
};

// Squared distance between two bases (Eq. 17, squared to stay smooth).
template <PointLayout L>
struct BaseDistanceElement {
  static constexpr int kVars = 4;
  L layout;
  std::vector<std::pair<int, int>> pairs;
  double min_distance;
  int num_elements() const { return layout.num_points() * static_cast<int>(pairs.size()); }
  int rows_per_element() const { return 1; }
  int Point(int e) const { return e / static_cast<int>(pairs.size()); }
  const std::pair<int, int>& Pair(int e) const { return pairs[e % pairs.size()]; }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 2; ++a) {
      index[a] = layout.BaseVar(Point(e), Pair(e).first, a);
      index[2 + a] = layout.BaseVar(Point(e), Pair(e).second, a);
    }
  }
  void RowBounds(int, int, double* lo, double* hi) const {
    *lo = min_distance * min_distance, *hi = nlp::kInfinity;
  }
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    const T dx = v[0] - v[2], dy = v[1] - v[3];
    out[0] = dx * dx + dy * dy;
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": distance of bases " + std::to_string(Pair(e).first + 1) +
           " and " + std::to_string(Pair(e).second + 1) + " (squared)";
  }
};

}  // namespace mcdpr::detail
