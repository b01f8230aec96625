// SPDX-License-Identifier: BSD-3-Clause
// A Component assembled from small identical elements, each a function of K variables written
// once as a template; values, exact Jacobians (ad::Jet1) and exact Hessians (ad::Jet2) follow.
// As a constraint, element e fills rows e*R .. e*R+R-1. As a cost term (Sum::kYes) every output
// of every element is added into the single cost row.
#pragma once

#include <array>
#include <concepts>
#include <string>
#include <vector>

#include "mcdpr/autodiff/jet.h"
#include "mcdpr/common/throw.h"
#include "mcdpr/nlp/component.h"

namespace mcdpr::nlp {

// What ElementComponent needs of an element type. An element with more than one row declares
// `static constexpr int kMaxRows` (at least its rows_per_element()): the evaluations then work in
// fixed buffers on the stack, with no allocation per call. When its outputs are affine in its
// variables
// it may also declare `static constexpr bool kLinear = true;` (no Hessian entries then). Where its
// second derivatives have a closed form that forward-mode ad::Jet2 cannot exploit, it may define
//   void WeightedHessian(int e, const double* v, const double* w, Eigen::Matrix<double, K, K>* h)
// filling h with sum_r w[r] d2 out_r / dv2; the Hessian then comes from it.
template <class E>
concept ComponentElement = requires(const E& e, int i, int* index, double* bound, const double* v,
                                    double* out, const ad::Jet1<E::kVars>* v1,
                                    ad::Jet1<E::kVars>* out1, const ad::Jet2<E::kVars>* v2,
                                    ad::Jet2<E::kVars>* out2) {
  requires E::kVars >
  0;                                                      // K, local variables per element
  { e.num_elements() } -> std::convertible_to<int>;       // how many elements
  { e.rows_per_element() } -> std::convertible_to<int>;   // R, the same for every element
  e.Variables(i, index);                                  // the K global variable indices
  e.RowBounds(i, i, bound, bound);                        // bounds of element e's row r
  e.Evaluate(i, v, out);                                  // the R outputs, in double,
  e.Evaluate(i, v1, out1);                                // with first derivatives,
  e.Evaluate(i, v2, out2);                                // and with second derivatives
  { e.Label(i, i) } -> std::convertible_to<std::string>;  // what element e's row r means
};

enum class Sum { kNo, kYes };

template <class E>
constexpr int MaxRowsOf() {
  if constexpr (requires { E::kMaxRows; })
    return E::kMaxRows;
  else
    return 1;
}

template <ComponentElement Element>
class ElementComponent : public Component {
 public:
  static constexpr int K = Element::kVars;
  static constexpr int kMaxRows = MaxRowsOf<Element>();

  ElementComponent(std::string name, Element element, Sum sum = Sum::kNo)
      : Component(std::move(name),
                  sum == Sum::kYes ? 1 : element.num_elements() * element.rows_per_element()),
        element_(std::move(element)),
        sum_(sum == Sum::kYes),
        rows_per_element_(element_.rows_per_element()),
        index_(element_.num_elements()) {
    MCDPR_THROW_UNLESS(rows_per_element_ >= 1 && rows_per_element_ <= kMaxRows, this->name(),
                       rows_per_element_, kMaxRows);
    for (int e = 0; e < element_.num_elements(); ++e) element_.Variables(e, index_[e].data());
  }

  const Element& element() const { return element_; }

  void Bounds(std::span<double> lower, std::span<double> upper) const override {
    if (sum_) {
      lower[0] = -kInfinity;
      upper[0] = kInfinity;
      return;
    }
    for (int e = 0; e < element_.num_elements(); ++e) {
      for (int r = 0; r < rows_per_element_; ++r) {
        element_.RowBounds(e, r, &lower[e * rows_per_element_ + r],
                           &upper[e * rows_per_element_ + r]);
      }
    }
  }

  void Values(std::span<const double> x, std::span<double> out) const override {
    std::array<double, kMaxRows> buffer;
    if (sum_) out[0] = 0;
    for (int e = 0; e < element_.num_elements(); ++e) {
      const std::array<double, K> v = Local(e, x);
      double* target = sum_ ? buffer.data() : &out[e * rows_per_element_];
      element_.Evaluate(e, v.data(), target);
      if (sum_) {
        for (int r = 0; r < rows_per_element_; ++r) out[0] += buffer[r];
      }
    }
  }

  int JacobianNonzeros() const override {
    return element_.num_elements() * (sum_ ? 1 : rows_per_element_) * K;
  }

  void JacobianStructure(std::span<int> rows, std::span<int> cols) const override {
    int n = 0;
    for (int e = 0; e < element_.num_elements(); ++e) {
      for (int r = 0; r < (sum_ ? 1 : rows_per_element_); ++r) {
        for (int k = 0; k < K; ++k, ++n) {
          rows[n] = sum_ ? 0 : e * rows_per_element_ + r;
          cols[n] = index_[e][k];
        }
      }
    }
  }

  void JacobianValues(std::span<const double> x, std::span<double> values) const override {
    using J = ad::Jet1<K>;
    std::array<J, kMaxRows> out;
    int n = 0;
    for (int e = 0; e < element_.num_elements(); ++e) {
      EvaluateWithDerivatives(e, x, out.data());
      if (sum_) {
        typename J::Vec g = J::Vec::Zero();
        for (int r = 0; r < rows_per_element_; ++r) g += out[r].g;
        for (int k = 0; k < K; ++k) values[n++] = g[k];
      } else {
        for (int r = 0; r < rows_per_element_; ++r) {
          for (int k = 0; k < K; ++k) values[n++] = out[r].g[k];
        }
      }
    }
  }

  static constexpr bool kLinear = requires { requires Element::kLinear; };
  static constexpr bool kClosedFormHessian =
      requires(const Element& el, const double* v, Eigen::Matrix<double, K, K>* h) {
    el.WeightedHessian(0, v, v, h);
  };

  int HessianNonzeros() const override {
    return kLinear ? 0 : element_.num_elements() * K * (K + 1) / 2;
  }

  void HessianStructure(std::span<int> rows, std::span<int> cols) const override {
    if constexpr (kLinear) return;
    int n = 0;
    for (int e = 0; e < element_.num_elements(); ++e) {
      for (int a = 0; a < K; ++a) {
        for (int b = 0; b <= a; ++b, ++n) {
          rows[n] = std::max(index_[e][a], index_[e][b]);
          cols[n] = std::min(index_[e][a], index_[e][b]);
        }
      }
    }
  }

  void HessianValues(std::span<const double> x, std::span<const double> weights,
                     std::span<double> values) const override {
    if constexpr (kLinear) return;
    if constexpr (kClosedFormHessian) {
      std::array<double, kMaxRows> w;
      Eigen::Matrix<double, K, K> h;
      int n = 0;
      for (int e = 0; e < element_.num_elements(); ++e) {
        const std::array<double, K> v = Local(e, x);
        for (int r = 0; r < rows_per_element_; ++r) w[r] = RowWeight(weights, e, r);
        element_.WeightedHessian(e, v.data(), w.data(), &h);
        for (int a = 0; a < K; ++a) {
          for (int b = 0; b <= a; ++b) values[n++] = h(a, b);
        }
      }
    } else {
      using J = ad::Jet2<K>;
      std::array<J, kMaxRows> out;
      int n = 0;
      for (int e = 0; e < element_.num_elements(); ++e) {
        EvaluateWithDerivatives(e, x, out.data());
        // Packed lower triangles share the (a, b <= a) order of HessianStructure.
        typename J::Packed h = J::Packed::Zero();
        for (int r = 0; r < rows_per_element_; ++r) {
          const double w = RowWeight(weights, e, r);
          if (w != 0) h += w * out[r].h;
        }
        for (int k = 0; k < J::kPacked; ++k) values[n++] = h[k];
      }
    }
  }

  std::string RowLabel(int row) const override {
    if (sum_) return name();
    return element_.Label(row / rows_per_element_, row % rows_per_element_);
  }

 private:
  // Element e's K variables at x.
  std::array<double, K> Local(int e, std::span<const double> x) const {
    std::array<double, K> v;
    for (int k = 0; k < K; ++k) v[k] = x[index_[e][k]];
    return v;
  }
  // The weight of element e's row r in the Hessian (a cost term: its single row's).
  double RowWeight(std::span<const double> weights, int e, int r) const {
    return sum_ ? weights[0] : weights[e * rows_per_element_ + r];
  }
  // Element e at x, with its K local variables seeded as the independent variables of J.
  template <class J>
  void EvaluateWithDerivatives(int e, std::span<const double> x, J* out) const {
    std::array<J, K> v;
    for (int k = 0; k < K; ++k) v[k] = J::Variable(x[index_[e][k]], k);
    element_.Evaluate(e, v.data(), out);
  }

  Element element_;
  bool sum_;
  int rows_per_element_;
  std::vector<std::array<int, K>> index_;
};

}  // namespace mcdpr::nlp
