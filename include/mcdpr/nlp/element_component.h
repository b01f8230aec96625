// A Component assembled from small identical elements, each a function of K variables written
// once as a template; values, exact Jacobians (ad::Jet1) and exact Hessians (ad::Jet2) follow.
//
// An Element type provides:
//   static constexpr int kVars;                       // K, local variables per element
//   int num_elements() const;
//   int rows_per_element() const;                     // R, the same for every element
//   void Variables(int e, int* index) const;          // the K global variable indices
//   void RowBounds(int e, int r, double* lo, double* hi) const;
//   template <class T> void Evaluate(int e, const T* v, T* out) const;  // R outputs
//   std::string Label(int e, int r) const;
// and, when its outputs are affine in its variables, `static constexpr bool kLinear = true;`
// (no Hessian entries then).
// As a constraint, element e fills rows e*R .. e*R+R-1. As a cost term (Sum::kYes) every output
// of every element is added into the single cost row.
#pragma once

#include <array>
#include <vector>

#include "mcdpr/autodiff/jet.h"
#include "mcdpr/nlp/component.h"

namespace mcdpr::nlp {

enum class Sum { kNo, kYes };

template <class Element>
class ElementComponent : public Component {
 public:
  static constexpr int K = Element::kVars;

  ElementComponent(std::string name, Element element, Sum sum = Sum::kNo)
      : Component(std::move(name),
                  sum == Sum::kYes ? 1 : element.num_elements() * element.rows_per_element()),
        element_(std::move(element)),
        sum_(sum == Sum::kYes),
        rows_per_element_(element_.rows_per_element()),
        index_(element_.num_elements()) {
    for (int e = 0; e < element_.num_elements(); ++e) element_.Variables(e, index_[e].data());
  }

  const Element& element() const { return element_; }

  void Bounds(double* lower, double* upper) const override {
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

  void Values(const double* x, double* out) const override {
    std::vector<double> buffer(rows_per_element_);
    if (sum_) out[0] = 0;
    for (int e = 0; e < element_.num_elements(); ++e) {
      std::array<double, K> v;
      for (int k = 0; k < K; ++k) v[k] = x[index_[e][k]];
      double* target = sum_ ? buffer.data() : out + e * rows_per_element_;
      element_.Evaluate(e, v.data(), target);
      if (sum_) {
        for (double b : buffer) out[0] += b;
      }
    }
  }

  int JacobianNonzeros() const override {
    return element_.num_elements() * (sum_ ? 1 : rows_per_element_) * K;
  }

  void JacobianStructure(int* rows, int* cols) const override {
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

  void JacobianValues(const double* x, double* values) const override {
    using J = ad::Jet1<K>;
    std::vector<J> out(rows_per_element_);
    int n = 0;
    for (int e = 0; e < element_.num_elements(); ++e) {
      EvaluateWithDerivatives(e, x, out.data());
      if (sum_) {
        typename J::Vec g = J::Vec::Zero();
        for (const J& o : out) g += o.g;
        for (int k = 0; k < K; ++k) values[n++] = g[k];
      } else {
        for (const J& o : out) {
          for (int k = 0; k < K; ++k) values[n++] = o.g[k];
        }
      }
    }
  }

  static constexpr bool kLinear = requires { requires Element::kLinear; };

  int HessianNonzeros() const override {
    return kLinear ? 0 : element_.num_elements() * K * (K + 1) / 2;
  }

  void HessianStructure(int* rows, int* cols) const override {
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

  void HessianValues(const double* x, const double* weights, double* values) const override {
    if constexpr (kLinear) return;
    using J = ad::Jet2<K>;
    std::vector<J> out(rows_per_element_);
    int n = 0;
    for (int e = 0; e < element_.num_elements(); ++e) {
      EvaluateWithDerivatives(e, x, out.data());
      // Packed lower triangles share the (a, b <= a) order of HessianStructure.
      typename J::Packed h = J::Packed::Zero();
      for (int r = 0; r < rows_per_element_; ++r) {
        const double w = sum_ ? weights[0] : weights[e * rows_per_element_ + r];
        if (w != 0) h += w * out[r].h;
      }
      for (int k = 0; k < J::kPacked; ++k) values[n++] = h[k];
    }
  }

  std::string RowLabel(int row) const override {
    if (sum_) return name();
    return element_.Label(row / rows_per_element_, row % rows_per_element_);
  }

 private:
  // Element e at x, with its K local variables seeded as the independent variables of J.
  template <class J>
  void EvaluateWithDerivatives(int e, const double* x, J* out) const {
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
