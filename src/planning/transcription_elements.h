// SPDX-License-Identifier: BSD-3-Clause
// Internal: the element functions of the transcription blocks (see transcription.h). Each is a
// template on the scalar type, so ElementComponent derives its exact Jacobian and Hessian.
#pragma once

#include <algorithm>
#include <array>
#include <concepts>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "mcdpr/model/geometry.h"
#include "mcdpr/nlp/element_component.h"
#include "mcdpr/nlp/problem.h"
#include "mcdpr/planning/keep_out_region.h"
#include "mcdpr/planning/transcription.h"
#include "mcdpr/wrench/available_wrench_set.h"
#include "mcdpr/wrench/cable.h"
#include "mcdpr/wrench/tipping.h"

namespace mcdpr::detail {

inline std::string Step(int node) { return "step " + std::to_string(node + 1); }

// x_i[c] - x_{i-1}[c] - dt xdot_i[c] = 0 for node i >= 1 and state component c.
struct EulerElement {
  static constexpr int kVars = 3;
  static constexpr bool kLinear = true;
  TranscriptionLayout layout;
  double dt;
  int num_elements() const { return (layout.num_nodes - 1) * layout.state_size(); }
  int rows_per_element() const { return 1; }
  int Node(int e) const { return 1 + e / layout.state_size(); }
  int Component(int e) const { return e % layout.state_size(); }
  void Variables(int e, int* index) const {
    index[0] = layout.State(Node(e), Component(e));
    index[1] = layout.State(Node(e) - 1, Component(e));
    index[2] = layout.Velocity(Node(e), Component(e));
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = *hi = 0; }
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    out[0] = v[0] - v[1] - dt * v[2];
  }
  std::string Label(int e, int) const {
    return Step(Node(e)) + ": Euler step of state " + std::to_string(Component(e));
  }
};

// The pose constraints hold at the points of a layout: the paper's nodes 2..N, and in the
// differential-drive transcription its nodes and the points between them. A Layout gives
//   num_points(), bases(), PlatformVar(q, a), BaseVar(q, j, a), CapacityVar(q, j),
//   MarginVar(q), PointName(q), and kHeadingVariables with HeadingVar(q, j) when it has them
// (the paper's bases keep fixed headings, given to the tipping block).
template <class L>
concept PointLayout = requires(const L& l, int q, int j) {
  { l.num_points() } -> std::convertible_to<int>;
  { l.bases() } -> std::convertible_to<int>;
  { l.PlatformVar(q, j) } -> std::convertible_to<int>;
  { l.BaseVar(q, j, 0) } -> std::convertible_to<int>;
  { l.CapacityVar(q, j) } -> std::convertible_to<int>;
  { l.MarginVar(q) } -> std::convertible_to<int>;
  { l.PointName(q) } -> std::convertible_to<std::string>;
  { L::kHeadingVariables } -> std::convertible_to<bool>;
};

// Elements over (point, base j): the common indexing of the per-base blocks.
template <PointLayout L>
struct PerPointBase {
  L layout;
  int num_elements() const { return layout.num_points() * layout.bases(); }
  int Point(int e) const { return e / layout.bases(); }
  int Base(int e) const { return e % layout.bases(); }
};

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

// A base outside every keep-out region (Eq. 18), one row per base and point: the soft minimum
// (sum_k rho_k^-Q)^(-1/Q) >= 1 of the regions' radii. It lies below min_k rho_k, so it is
// conservative, and equals it near a single region; one row instead of one per region keeps the
// KKT system small (IPOPT's cost per iteration grows with its rows).
template <PointLayout L>
struct ClearanceElement : PerPointBase<L> {
  using PerPointBase<L>::layout, PerPointBase<L>::Point, PerPointBase<L>::Base;
  static constexpr int kVars = 2;
  static constexpr double kSoftMinExponent = 16;    // Q
  std::vector<std::vector<KeepOutRegion>> regions;  // per base
  std::vector<double> lower;                        // per element: 1, or more for a margin
  int rows_per_element() const { return 1; }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 2; ++a) index[a] = layout.BaseVar(Point(e), Base(e), a);
  }
  void RowBounds(int e, int, double* lo, double* hi) const { *lo = lower[e], *hi = nlp::kInfinity; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    using std::pow;
    T sum = T(0.0);
    for (const KeepOutRegion& r : regions[Base(e)])
      sum = sum + pow(r.Radius(v[0], v[1]), -kSoftMinExponent);
    out[0] = pow(sum, -1.0 / kSoftMinExponent);
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": base " + std::to_string(Base(e) + 1) +
           " clear of every table and obstacle";
  }
};

// A base clear of every moving obstacle where the obstacle is at the point's time (beyond the
// paper): |b_j - c_m(t_q)|^2 / R^2 >= lower, R = r_m + the base's inflation. The centre c_m(t_q)
// is a constant of the row (the points' times are fixed), so a row is a quadratic in the base's
// position; one row per point, base and moving obstacle.
template <PointLayout L>
struct MovingClearanceElement {
  static constexpr int kVars = 2;
  L layout;
  std::vector<std::string> names;       // per obstacle
  std::vector<Eigen::Vector2d> center;  // per (point, obstacle): c_m(t_q)
  std::vector<double> radius;           // per (base, obstacle): R
  std::vector<double> lower;            // per element
  int obstacles() const { return static_cast<int>(names.size()); }
  int num_elements() const { return layout.num_points() * layout.bases() * obstacles(); }
  int rows_per_element() const { return 1; }
  int Point(int e) const { return e / (layout.bases() * obstacles()); }
  int Base(int e) const { return (e / obstacles()) % layout.bases(); }
  int Obstacle(int e) const { return e % obstacles(); }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 2; ++a) index[a] = layout.BaseVar(Point(e), Base(e), a);
  }
  void RowBounds(int e, int, double* lo, double* hi) const { *lo = lower[e], *hi = nlp::kInfinity; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    const Eigen::Vector2d& c = center[Point(e) * obstacles() + Obstacle(e)];
    const double r = radius[Base(e) * obstacles() + Obstacle(e)];
    const T dx = (v[0] - c.x()) * (1.0 / r), dy = (v[1] - c.y()) * (1.0 / r);
    out[0] = dx * dx + dy * dy;
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": base " + std::to_string(Base(e) + 1) +
           " clear of moving obstacle " + names[Obstacle(e)];
  }
};

// Cable j clear of every table and obstacle volume (beyond the paper, which only asks it of the
// bases; CASPR and WireX check it), one row per point and cable. Along the cable from the
// platform P to its exit point A, the part below a volume's top H is the first
// lambda_H = (H - P_z) / (A_z - P_z) of it; kSamples + 1 points spread over that part (lambda_H
// smoothed from above, so that they cover it) must each be outside the volume's footprint or
// above its top:  g = smooth max(rho(S_xy) - 1, (S_z - H) / a) >= 0, a the footprint's smaller
// semi-axis. The row is a soft minimum over volumes and samples, -log(sum exp(-k g)) / k, below
// the true minimum by at most log(terms) / k.
template <PointLayout L>
struct CableClearanceElement : PerPointBase<L> {
  using PerPointBase<L>::layout, PerPointBase<L>::Point, PerPointBase<L>::Base;
  static constexpr int kVars = 5;
  static constexpr int kSamples = 4;
  // A moving obstacle may be as tall as the cable (a person): 16 samples along a 2.5 m cable are
  // 16 cm apart, and a cable passing between two of them enters a 30 cm disc by under 1 cm.
  static constexpr int kMovingSamples = 16;
  static constexpr double kSharpness = 50;  // k
  static constexpr double kSmoothing = 1e-3;
  struct Volume {
    KeepOutRegion footprint;
    double height;
  };
  std::vector<Volume> volumes;
  // The moving obstacles where they are at each point's time: per (point, obstacle).
  std::vector<Volume> moving;
  int moving_per_point = 0;
  std::vector<double> exit_height;  // per base
  int rows_per_element() const { return 1; }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 3; ++a) index[a] = layout.PlatformVar(Point(e), a);
    for (int a = 0; a < 2; ++a) index[3 + a] = layout.BaseVar(Point(e), Base(e), a);
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = 0, *hi = nlp::kInfinity; }
  // The terms of the soft minimum, volume by volume and sample by sample; `wanted` (one flag per
  // term, or null: all) leaves the others out of the result.
  template <class T>
  std::vector<T> Terms(int e, const T* v, const std::vector<char>* wanted) const {
    using std::sqrt;
    const double az = exit_height[Base(e)];
    const T dx = v[3] - v[0], dy = v[4] - v[1], dz = T(az) - v[2];
    std::vector<T> g;
    int term = 0;
    auto clear_of = [&](const Volume& f, int samples) {
      if (wanted && std::none_of(wanted->begin() + term, wanted->begin() + term + samples + 1,
                                 [](char w) { return w != 0; })) {
        term += samples + 1;
        return;
      }
      // The smooth upper bound 0.5 (c + sqrt(c^2 + eps^2)) of max(c, 0).
      const T c = (T(f.height) - v[2]) / dz;
      T lambda = 0.5 * (c + sqrt(c * c + kSmoothing * kSmoothing));
      if (f.height >= az) {
        // A volume as tall as the exit point (a person) covers the whole cable: the samples stop
        // at A (a smooth min(lambda, 1)), not past it.
        const T over = lambda - 1.0;
        lambda = 0.5 * (lambda + 1.0 - sqrt(over * over + kSmoothing * kSmoothing));
      }
      const double scale = f.footprint.semi_axes.minCoeff();
      for (int m = 0; m <= samples; ++m, ++term) {
        if (wanted && !(*wanted)[term]) continue;
        const T at = lambda * (static_cast<double>(m) / samples);
        const T x = v[0] + at * dx, y = v[1] + at * dy, z = v[2] + at * dz;
        // (rho^q - 1) / q: the sign of rho - 1 and its slope at the boundary, smooth everywhere.
        const T outside = (f.footprint.RadiusPower(x, y) - 1.0) * (1.0 / f.footprint.exponent);
        const T above = (z - f.height) * (1.0 / scale);
        const T d = outside - above;
        g.push_back(0.5 * (outside + above + sqrt(d * d + kSmoothing * kSmoothing) - kSmoothing));
      }
    };
    for (const Volume& f : volumes) clear_of(f, kSamples);
    for (int m = 0; m < moving_per_point; ++m)
      clear_of(moving[Point(e) * moving_per_point + m], kMovingSamples);
    return g;
  }
  // A term with k (g - min g) above this weighs under e^-50 = 2e-22 in the soft minimum: leaving
  // it out changes neither the value nor any derivative in double precision, so derivatives are
  // taken of the terms near the minimum only.
  static constexpr double kNegligible = 50;
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    using std::exp;
    using std::log;
    std::vector<T> g;
    if constexpr (std::is_same_v<T, double>) {
      g = Terms(e, v, nullptr);
    } else {
      std::array<double, kVars> plain;
      for (int k = 0; k < kVars; ++k) plain[k] = ad::Value(v[k]);
      const std::vector<double> values = Terms(e, plain.data(), nullptr);
      const double least = *std::min_element(values.begin(), values.end());
      std::vector<char> wanted(values.size());
      for (std::size_t t = 0; t < values.size(); ++t) {
        wanted[t] = kSharpness * (values[t] - least) <= kNegligible;
      }
      g = Terms(e, v, &wanted);
    }
    // Shifted by the smallest term, which leaves the value and its derivatives as they are and
    // keeps exp from underflowing to a zero sum.
    const T low = *std::min_element(
        g.begin(), g.end(), [](const T& a, const T& b) { return ad::Value(a) < ad::Value(b); });
    T sum = T(0.0);
    for (const T& t : g) sum = sum + exp((t - low) * (-kSharpness));
    out[0] = low - log(sum) * (1.0 / kSharpness);
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": cable " + std::to_string(Base(e) + 1) +
           " clear of every table and obstacle" +
           (moving_per_point ? ", moving ones included" : "");
  }
};

// Epigraph of the capacity margin at one point: for every facet (a, b, sign) and RWS vertex,
// s(p, b, tau) - mu >= 0, with the facet offsets smoothed by ad::SmoothPositivePart.
template <PointLayout L, int M>
struct WrenchMarginElement {
  static constexpr int kVars = 3 + 3 * M + 1;
  L layout;
  std::vector<double> exit_height;
  double tension_min;
  std::vector<Eigen::Vector3d> vertices;
  int num_elements() const { return layout.num_points(); }
  int rows_per_element() const { return M * (M - 1) * static_cast<int>(vertices.size()); }
  void Variables(int q, int* index) const {
    for (int a = 0; a < 3; ++a) index[a] = layout.PlatformVar(q, a);
    for (int j = 0; j < M; ++j) {
      for (int a = 0; a < 2; ++a) index[3 + 2 * j + a] = layout.BaseVar(q, j, a);
      index[3 + 2 * M + j] = layout.CapacityVar(q, j);
    }
    index[3 + 3 * M] = layout.MarginVar(q);
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = 0, *hi = nlp::kInfinity; }
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    const ad::V3<T> p(v[0], v[1], v[2]);
    ad::V3<T> u[M];
    T lo[M], hi[M];
    for (int j = 0; j < M; ++j) {
      u[j] = MakeCable(p, v[3 + 2 * j], v[4 + 2 * j], exit_height[j]).u;
      lo[j] = T(tension_min);
      hi[j] = v[3 + 2 * M + j];
    }
    const T& mu = v[3 + 3 * M];
    auto smooth = [](const T& c) { return ad::SmoothPositivePart(c, kFacetSmoothing); };
    auto direction = [&](int l) -> const ad::V3<T>& { return u[l]; };
    const int nv = static_cast<int>(vertices.size());
    int r = 0;
    for (int a = 0; a < M; ++a) {
      for (int b = a + 1; b < M; ++b) {
        const ad::V3<T> c = ad::Cross(u[a], u[b]);
        const ad::V3<T> n = c * (T(1.0) / ad::Norm(c));
        T plus, minus;
        SupportBothSigns(n, direction, lo, hi, M, a, b, smooth, &plus, &minus);
        // Rows of +n, then of -n, one per RWS vertex.
        for (int d = 0; d < nv; ++d) {
          const T along = ad::Dot(n, vertices[d]);
          out[r + d] = plus - along - mu;
          out[r + nv + d] = minus + along - mu;
        }
        r += 2 * nv;
      }
    }
  }
  // Every row is plus - along - mu or minus + along - mu of its facet: their weighted Hessian is
  // W+ d2 plus + W- d2 minus + sum_axis C_axis d2 n_axis (W+-: the weights of the facet's rows of
  // each sign, C the vertices weighted by their rows). Each piece is differentiated on the few
  // variables it depends on: a cable's direction on the platform's and its base's 5, a facet's
  // normal on 7 (ad::Jet2), a cable's share of the support on 10 by the chain rule through the
  // scalar n.u_l, where ad::Jet2<K> of Evaluate carries all K = 3 + 3M + 1 through every
  // operation.
  void WeightedHessian(int, const double* v, const double* w,
                       Eigen::Matrix<double, kVars, kVars>* hessian) const {
    using J5 = ad::Jet2<5>;
    using J7 = ad::Jet2<7>;
    auto base_x = [](int j) { return 3 + 2 * j; };
    hessian->setZero();
    const ad::V3<J5> p(J5::Variable(v[0], 0), J5::Variable(v[1], 1), J5::Variable(v[2], 2));
    std::array<ad::V3<J5>, M> u;
    for (int j = 0; j < M; ++j) {
      u[j] = MakeCable(p, J5::Variable(v[base_x(j)], 3), J5::Variable(v[base_x(j) + 1], 4),
                       exit_height[j])
                 .u;
    }
    const int nv = static_cast<int>(vertices.size());
    int r = 0;
    for (int a = 0; a < M; ++a) {
      for (int b = a + 1; b < M; ++b) {
        double plus_weight = 0, minus_weight = 0;
        Eigen::Vector3d along = Eigen::Vector3d::Zero();
        for (int d = 0; d < nv; ++d) {
          plus_weight += w[r + d];
          minus_weight += w[r + nv + d];
          along += (w[r + nv + d] - w[r + d]) * vertices[d];
        }
        r += 2 * nv;
        // The normal on (platform, base a, base b), locals 0..6.
        const ad::V3<J7> c =
            ad::Cross(ad::Lift<7>(u[a], {0, 1, 2, 3, 4}), ad::Lift<7>(u[b], {0, 1, 2, 5, 6}));
        const ad::V3<J7> n = c * (J7(1.0) / ad::Norm(c));
        const std::array<int, 7> n_vars{
            0, 1, 2, base_x(a), base_x(a) + 1, base_x(b), base_x(b) + 1};
        ad::AddHessian(n.x, along.x(), n_vars, hessian);
        ad::AddHessian(n.y, along.y(), n_vars, hessian);
        ad::AddHessian(n.z, along.z(), n_vars, hessian);
        // Each other cable's share of both supports, through c = n.u_l: plus gets
        // c lo + (tau_l - lo) P(c), minus (tau_l - lo) P(-c) - c lo (P the smooth positive
        // part), so their weighted Hessian is alpha d2c + beta dc dc' + delta (e_tau dc' + dc
        // e_tau'). Locals: the normal's 7, base l's 2, tau_l.
        for (int l = 0; l < M; ++l) {
          if (l == a || l == b) continue;
          using Vec10 = Eigen::Matrix<double, 10, 1>;
          Vec10 dc = Vec10::Zero();
          Eigen::Matrix<double, 10, 10> d2c = Eigen::Matrix<double, 10, 10>::Zero();
          double c = 0;
          for (int k = 0; k < 3; ++k) {
            const J7& nk = k == 0 ? n.x : k == 1 ? n.y : n.z;
            const J5& uk = k == 0 ? u[l].x : k == 1 ? u[l].y : u[l].z;
            c += nk.a * uk.a;
            Vec10 dn = Vec10::Zero(), du = Vec10::Zero();
            dn.head<7>() = nk.g;
            du.head<3>() = uk.g.head<3>();
            du.segment<2>(7) = uk.g.tail<2>();
            dc += uk.a * dn + nk.a * du;
            d2c.topLeftCorner<7, 7>() += uk.a * nk.HessianMatrix();
            const Eigen::Matrix<double, 5, 5> hu = nk.a * uk.HessianMatrix();
            constexpr std::array<int, 5> kU{0, 1, 2, 7, 8};
            for (int r = 0; r < 5; ++r) {
              for (int q = 0; q < 5; ++q) d2c(kU[r], kU[q]) += hu(r, q);
            }
            d2c += dn * du.transpose() + du * dn.transpose();
          }
          const double width = v[3 + 2 * M + l] - tension_min;
          const double e2 = kFacetSmoothing * kFacetSmoothing;
          auto slope = [&](double x) { return 0.5 * (1 + x / std::sqrt(x * x + e2)); };
          auto curvature = [&](double x) { return 0.5 * e2 / std::pow(x * x + e2, 1.5); };
          const double alpha = plus_weight * (tension_min + width * slope(c)) -
                               minus_weight * (tension_min + width * slope(-c));
          const double beta = width * (plus_weight * curvature(c) + minus_weight * curvature(-c));
          const double delta = plus_weight * slope(c) - minus_weight * slope(-c);
          Eigen::Matrix<double, 10, 10> h = alpha * d2c + beta * dc * dc.transpose();
          h.row(9) += delta * dc.transpose();
          h.col(9) += delta * dc;
          const std::array<int, 10> vars{0,
                                         1,
                                         2,
                                         base_x(a),
                                         base_x(a) + 1,
                                         base_x(b),
                                         base_x(b) + 1,
                                         base_x(l),
                                         base_x(l) + 1,
                                         3 + 2 * M + l};
          for (int r = 0; r < 10; ++r) {
            for (int q = 0; q < 10; ++q) (*hessian)(vars[r], vars[q]) += h(r, q);
          }
        }
      }
    }
  }
  std::string Label(int q, int r) const {
    const int per_facet = static_cast<int>(vertices.size());
    return layout.PointName(q) + ": capacity margin, facet " + std::to_string(r / per_facet) +
           ", RWS vertex " + std::to_string(r % per_facet);
  }
};

// -k1 mu at the first `nodes` points, the nodes 2..N of both layouts (Eq. 13, first term).
template <PointLayout L>
struct MarginCostElement {
  static constexpr int kVars = 1;
  static constexpr bool kLinear = true;
  L layout;
  int nodes;
  double weight;
  int num_elements() const { return nodes; }
  int rows_per_element() const { return 1; }
  void Variables(int q, int* index) const { index[0] = layout.MarginVar(q); }
  void RowBounds(int, int, double*, double*) const {}
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    out[0] = -weight * v[0];
  }
  std::string Label(int q, int) const { return layout.PointName(q) + ": margin cost"; }
};

// k2 |b_j,i - b_j,i-1|^2 = k2 dt^2 |bdot_j,i|^2 (Eq. 13, second term, through Eq. 11).
struct BaseMotionCostElement {
  static constexpr int kVars = 2;
  TranscriptionLayout layout;
  double weight, dt;
  int num_elements() const { return (layout.num_nodes - 1) * layout.num_bases; }
  int Node(int e) const { return 1 + e / layout.num_bases; }
  int Base(int e) const { return e % layout.num_bases; }
  int rows_per_element() const { return 1; }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 2; ++a) index[a] = layout.Velocity(Node(e), 3 + 2 * Base(e) + a);
  }
  void RowBounds(int, int, double*, double*) const {}
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    out[0] = (weight * dt * dt) * (v[0] * v[0] + v[1] * v[1]);
  }
  std::string Label(int e, int) const { return Step(Node(e)) + ": base motion cost"; }
};

// The preconditions both transcriptions share: 3 to kMaxPlannerBases bases, and a tightening of
// one entry per node where it has any. Throws std::invalid_argument naming the offending size.
// The spec's static keep-out regions (shared, not copied), or the scenario's built here.
inline std::shared_ptr<const StaticKeepOut> KeepOutOf(const Scenario& s,
                                                      const TranscriptionSpec& spec) {
  return spec.keep_out ? spec.keep_out
                       : std::make_shared<const StaticKeepOut>(MakeStaticKeepOut(s));
}

inline void CheckTranscriptionInput(int p, const TranscriptionSpec& spec) {
  if (p < 3 || p > kMaxPlannerBases) {
    throw std::invalid_argument("the planner supports 3 to " + std::to_string(kMaxPlannerBases) +
                                " bases (the scenario has " + std::to_string(p) + ")");
  }
  const Tightening& tight = spec.tightening;
  for (const auto* per_node : {&tight.speed_scale, &tight.bound_margin, &tight.clearance_margin}) {
    if (!per_node->empty() && static_cast<int>(per_node->size()) != spec.num_nodes) {
      throw std::invalid_argument("tightening: one entry per node expected, got " +
                                  std::to_string(per_node->size()) + " for " +
                                  std::to_string(spec.num_nodes) + " nodes");
    }
  }
}

template <class E>
std::unique_ptr<nlp::Component> Block(const std::string& name, E element,
                                      nlp::Sum sum = nlp::Sum::kNo) {
  return std::make_unique<nlp::ElementComponent<E>>(name, std::move(element), sum);
}

inline std::vector<Eigen::Vector3d> RwsVertices(const RequiredWrenchSet& rws) {
  std::vector<Eigen::Vector3d> vertices;
  if (rws.half_width.isZero()) return {rws.center};
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector3d v = rws.center;
    for (int a = 0; a < 3; ++a) v[a] += ((corner >> a) & 1 ? 1 : -1) * rws.half_width[a];
    vertices.push_back(v);
  }
  return vertices;
}

template <PointLayout L, int M>
std::unique_ptr<nlp::Component> WrenchBlock(const L& layout, const WrenchModel& model) {
  WrenchMarginElement<L, M> e;
  e.layout = layout;
  for (int j = 0; j < M; ++j) e.exit_height.push_back(model.exit_height(j));
  e.tension_min = model.tension_min();
  e.vertices = RwsVertices(model.rws());
  return Block("wrench_margin", std::move(e));
}

template <PointLayout L>
std::unique_ptr<nlp::Component> WrenchBlockFor(const L& layout, const WrenchModel& model) {
  switch (layout.bases()) {
    case 3:
      return WrenchBlock<L, 3>(layout, model);
    case 4:
      return WrenchBlock<L, 4>(layout, model);
    case 5:
      return WrenchBlock<L, 5>(layout, model);
    case 6:
      return WrenchBlock<L, 6>(layout, model);
    case 7:
      return WrenchBlock<L, 7>(layout, model);
    case 8:
      return WrenchBlock<L, 8>(layout, model);
    default:
      throw std::logic_error("WrenchBlockFor: unsupported base count");
  }
}

// The headings of a configuration's bases, for a layout without heading variables.
inline std::vector<HeadingDirection<double>> FixedHeadings(const Eigen::VectorXd& config, int p) {
  std::vector<HeadingDirection<double>> out;
  for (int j = 0; j < p; ++j) out.push_back(DirectionOf(config[Config::Heading(j)]));
  return out;
}

// The moving_clearance block of a layout whose points have times (PointTime), with
// margin(q, j, m) m of extra distance; nothing when the scenario has no moving obstacle.
template <PointLayout L, class Margin>
void AddMovingClearance(nlp::Problem& problem, const Scenario& s, const L& layout,
                        Margin&& margin) {
  const Environment& env = s.environment;
  if (env.moving_obstacles.empty()) return;
  MovingClearanceElement<L> e;
  e.layout = layout;
  for (const MovingObstacle& o : env.moving_obstacles) e.names.push_back(o.name);
  for (int q = 0; q < layout.num_points(); ++q) {
    for (const MovingObstacle& o : env.moving_obstacles)
      e.center.push_back(CenterAt(o, layout.PointTime(q)));
  }
  for (const BaseSpec& b : s.robot.bases) {
    for (const MovingObstacle& o : env.moving_obstacles)
      e.radius.push_back(o.radius + Inflation(b, env));
  }
  for (int k = 0; k < e.num_elements(); ++k) {
    const double r = e.radius[e.Base(k) * e.obstacles() + e.Obstacle(k)];
    const double grown = 1.0 + margin(e.Point(k), e.Base(k), e.Obstacle(k)) / r;
    e.lower.push_back(grown * grown);
  }
  problem.AddConstraint(Block("moving_clearance", std::move(e)));
}

// How far inside their bounds the points hold two of the pose constraints, m.
struct PoseMargins {
  double cable_length = 0;
  double base_distance = 0;
};

// The paper's pose constraints at every point of the layout (Eqs. 5-8, 16-18): cable_length and
// base_distance (margins.* m inside their bounds), clearance (with clearance_margin(point, base)
// m of extra distance; omitted when there is nothing to clear), tipping and wrench_margin.
template <PointLayout L, class ClearanceMargin>
void AddPoseConstraints(nlp::Problem& problem, const Scenario& s, const WrenchModel& model,
                        const L& layout, const StaticKeepOut& keep_out,
                        const std::vector<HeadingDirection<double>>& fixed_headings,
                        const PoseMargins& margins, ClearanceMargin&& clearance_margin) {
  const int p = s.robot.num_bases();
  CableLengthElement<L> cable;
  cable.layout = layout;
  for (int j = 0; j < p; ++j) cable.exit_height.push_back(s.robot.bases[j].exit_height);
  cable.length_min = s.robot.cables.length_min + margins.cable_length;
  cable.length_max = s.robot.cables.length_max - margins.cable_length;
  problem.AddConstraint(Block("cable_length", std::move(cable)));

  BaseDistanceElement<L> distance{layout, {}, s.robot.min_base_distance + margins.base_distance};
  for (int h = 0; h < p; ++h) {
    for (int j = h + 1; j < p; ++j) distance.pairs.emplace_back(h, j);
  }
  problem.AddConstraint(Block("base_distance", std::move(distance)));

  ClearanceElement<L> clearance;
  clearance.layout = layout;
  bool any_region = false;
  for (int j = 0; j < p; ++j) {
    clearance.regions.push_back(keep_out.bases[j]);
    any_region = any_region || !clearance.regions.back().empty();
  }
  clearance.lower.assign(clearance.num_elements(), 1.0);
  {
    // rho grows by distance / semi-axis away from a region, so a margin over the smallest
    // semi-axis is at least that margin in distance from every region.
    std::vector<double> smallest(p, nlp::kInfinity);
    for (int j = 0; j < p; ++j) {
      for (const KeepOutRegion& r : clearance.regions[j])
        smallest[j] = std::min(smallest[j], r.semi_axes.minCoeff());
    }
    for (int e = 0; e < clearance.num_elements(); ++e) {
      const int j = clearance.Base(e);
      clearance.lower[e] += clearance_margin(clearance.Point(e), j) / smallest[j];
    }
  }
  if (any_region) problem.AddConstraint(Block("clearance", std::move(clearance)));

  TippingElement<L> tipping{layout, {}, fixed_headings, {}};
  for (int j = 0; j < p; ++j) {
    tipping.tipping.push_back(model.tipping(j));
    for (int o = 0; o < static_cast<int>(model.tipping(j).edges.size()); ++o) {
      tipping.base_edge.emplace_back(j, o);
    }
  }
  problem.AddConstraint(Block("tipping", std::move(tipping)));
  problem.AddConstraint(WrenchBlockFor(layout, model));
}

}  // namespace mcdpr::detail
