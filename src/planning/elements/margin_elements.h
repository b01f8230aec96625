// SPDX-License-Identifier: BSD-3-Clause
// Internal: the capacity margin at each point (its epigraph over the available wrench set's
// facets, Eqs. 7-8) and its cost (Eq. 13, first term).
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mcdpr/wrench/available_wrench_set.h"
#include "mcdpr/wrench/cable.h"
#include "mcdpr/wrench/wrench_model.h"
#include "point_layout.h"

namespace mcdpr::detail {

// Epigraph of the capacity margin at one point: for every facet (a, b, sign) and RWS vertex,
// s(p, b, tau) - mu >= 0, with the facet offsets smoothed by ad::SmoothPositivePart.
template <PointLayout L, int M>
struct WrenchMarginElement {
  static constexpr int kVars = 3 + 3 * M + 1;
  static constexpr int kMaxRows = M * (M - 1) * 8;  // facets times RWS vertices (RwsVertices)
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

}  // namespace mcdpr::detail
