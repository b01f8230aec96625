// SPDX-License-Identifier: BSD-3-Clause
// Forward-mode automatic differentiation with a fixed number K of local variables.
//
// Jet1<K> carries a value and its gradient; Jet2<K> also carries the Hessian. The model code is
// written once as templates on the scalar type, so the same function yields values (double),
// exact Jacobians (Jet1) and exact Hessians (Jet2). Only the operations the model needs exist.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "mcdpr/autodiff/vec3.h"

namespace mcdpr::ad {

template <int K>
struct Jet1 {
  using Vec = Eigen::Matrix<double, K, 1>;
  double a = 0;
  Vec g = Vec::Zero();

  Jet1() = default;
  Jet1(double value) : a(value) {}  // NOLINT: constants promote implicitly, as doubles do
  Jet1(double value, const Vec& grad) : a(value), g(grad) {}
  // The i-th independent variable.
  static Jet1 Variable(double value, int i) {
    Jet1 j(value);
    j.g[i] = 1.0;
    return j;
  }
  // Applies a scalar function with first derivative d1 (chain rule).
  Jet1 Chain(double value, double d1) const { return Jet1(value, d1 * g); }
};

template <int K>
struct Jet2 {
  using Vec = Eigen::Matrix<double, K, 1>;
  using Mat = Eigen::Matrix<double, K, K>;
  // The Hessian is symmetric: only its lower triangle is kept, row by row, (r, c) with c <= r
  // at r (r + 1) / 2 + c. This halves the work of every operation.
  static constexpr int kPacked = K * (K + 1) / 2;
  using Packed = Eigen::Matrix<double, kPacked, 1>;
  double a = 0;
  Vec g = Vec::Zero();
  Packed h = Packed::Zero();

  Jet2() = default;
  Jet2(double value) : a(value) {}  // NOLINT
  Jet2(double value, const Vec& grad, const Packed& hess) : a(value), g(grad), h(hess) {}
  static Jet2 Variable(double value, int i) {
    Jet2 j(value);
    j.g[i] = 1.0;
    return j;
  }
  static constexpr int Index(int r, int c) { return r * (r + 1) / 2 + c; }
  double Hessian(int r, int c) const { return r >= c ? h[Index(r, c)] : h[Index(c, r)]; }
  Mat HessianMatrix() const {
    Mat m;
    for (int r = 0; r < K; ++r) {
      for (int c = 0; c < K; ++c) m(r, c) = Hessian(r, c);
    }
    return m;
  }
  // Packed lower triangle of x y^T + y x^T.
  static Packed SymmetricOuter(const Vec& x, const Vec& y) {
    Packed out;
    for (int r = 0, k = 0; r < K; ++r) {
      for (int c = 0; c <= r; ++c, ++k) out[k] = x[r] * y[c] + y[r] * x[c];
    }
    return out;
  }
  // Applies a scalar function with derivatives d1, d2 (second-order chain rule).
  Jet2 Chain(double value, double d1, double d2) const {
    return Jet2(value, d1 * g, d1 * h + (0.5 * d2) * SymmetricOuter(g, g));
  }
};

// ---- Jet1 arithmetic -------------------------------------------------------------------------
template <int K>
Jet1<K> operator+(const Jet1<K>& x, const Jet1<K>& y) {
  return {x.a + y.a, x.g + y.g};
}
template <int K>
Jet1<K> operator-(const Jet1<K>& x, const Jet1<K>& y) {
  return {x.a - y.a, x.g - y.g};
}
template <int K>
Jet1<K> operator-(const Jet1<K>& x) {
  return {-x.a, -x.g};
}
template <int K>
Jet1<K> operator*(const Jet1<K>& x, const Jet1<K>& y) {
  return {x.a * y.a, y.a * x.g + x.a * y.g};
}
template <int K>
Jet1<K> operator/(const Jet1<K>& x, const Jet1<K>& y) {
  const double inv = 1.0 / y.a;
  return {x.a * inv, (x.g - (x.a * inv) * y.g) * inv};
}
template <int K>
Jet1<K> operator+(const Jet1<K>& x, double c) {
  return {x.a + c, x.g};
}
template <int K>
Jet1<K> operator+(double c, const Jet1<K>& x) {
  return {x.a + c, x.g};
}
template <int K>
Jet1<K> operator-(const Jet1<K>& x, double c) {
  return {x.a - c, x.g};
}
template <int K>
Jet1<K> operator-(double c, const Jet1<K>& x) {
  return {c - x.a, -x.g};
}
template <int K>
Jet1<K> operator*(const Jet1<K>& x, double c) {
  return {x.a * c, x.g * c};
}
template <int K>
Jet1<K> operator*(double c, const Jet1<K>& x) {
  return {x.a * c, x.g * c};
}
template <int K>
Jet1<K> operator/(const Jet1<K>& x, double c) {
  return {x.a / c, x.g / c};
}
template <int K>
Jet1<K> operator/(double c, const Jet1<K>& x) {
  const double v = c / x.a;
  return x.Chain(v, -v / x.a);
}
template <int K>
Jet1<K>& operator+=(Jet1<K>& x, const Jet1<K>& y) {
  x.a += y.a;
  x.g += y.g;
  return x;
}
template <int K>
Jet1<K>& operator-=(Jet1<K>& x, const Jet1<K>& y) {
  x.a -= y.a;
  x.g -= y.g;
  return x;
}
template <int K>
Jet1<K> sqrt(const Jet1<K>& x) {
  const double s = std::sqrt(x.a);
  return x.Chain(s, 0.5 / s);
}
// x^e for x > 0.
template <int K>
Jet1<K> pow(const Jet1<K>& x, double e) {
  const double v = std::pow(x.a, e);
  return x.Chain(v, e * v / x.a);
}
template <int K>
Jet1<K> sin(const Jet1<K>& x) {
  return x.Chain(std::sin(x.a), std::cos(x.a));
}
template <int K>
Jet1<K> cos(const Jet1<K>& x) {
  return x.Chain(std::cos(x.a), -std::sin(x.a));
}
template <int K>
Jet1<K> exp(const Jet1<K>& x) {
  const double v = std::exp(x.a);
  return x.Chain(v, v);
}
template <int K>
Jet1<K> log(const Jet1<K>& x) {
  return x.Chain(std::log(x.a), 1.0 / x.a);
}

// ---- Jet2 arithmetic -------------------------------------------------------------------------
template <int K>
Jet2<K> operator+(const Jet2<K>& x, const Jet2<K>& y) {
  return {x.a + y.a, x.g + y.g, x.h + y.h};
}
template <int K>
Jet2<K> operator-(const Jet2<K>& x, const Jet2<K>& y) {
  return {x.a - y.a, x.g - y.g, x.h - y.h};
}
template <int K>
Jet2<K> operator-(const Jet2<K>& x) {
  return {-x.a, -x.g, -x.h};
}
template <int K>
Jet2<K> operator*(const Jet2<K>& x, const Jet2<K>& y) {
  return {x.a * y.a, y.a * x.g + x.a * y.g,
          y.a * x.h + x.a * y.h + Jet2<K>::SymmetricOuter(x.g, y.g)};
}
template <int K>
Jet2<K> operator/(const Jet2<K>& x, const Jet2<K>& y) {
  const double inv = 1.0 / y.a;
  return x * y.Chain(inv, -inv * inv, 2.0 * inv * inv * inv);
}
template <int K>
Jet2<K> operator+(const Jet2<K>& x, double c) {
  return {x.a + c, x.g, x.h};
}
template <int K>
Jet2<K> operator+(double c, const Jet2<K>& x) {
  return {x.a + c, x.g, x.h};
}
template <int K>
Jet2<K> operator-(const Jet2<K>& x, double c) {
  return {x.a - c, x.g, x.h};
}
template <int K>
Jet2<K> operator-(double c, const Jet2<K>& x) {
  return {c - x.a, -x.g, -x.h};
}
template <int K>
Jet2<K> operator*(const Jet2<K>& x, double c) {
  return {x.a * c, x.g * c, x.h * c};
}
template <int K>
Jet2<K> operator*(double c, const Jet2<K>& x) {
  return {x.a * c, x.g * c, x.h * c};
}
template <int K>
Jet2<K> operator/(const Jet2<K>& x, double c) {
  return x * (1.0 / c);
}
template <int K>
Jet2<K> operator/(double c, const Jet2<K>& x) {
  const double inv = 1.0 / x.a;
  return x.Chain(c * inv, -c * inv * inv, 2.0 * c * inv * inv * inv);
}
template <int K>
Jet2<K>& operator+=(Jet2<K>& x, const Jet2<K>& y) {
  x.a += y.a;
  x.g += y.g;
  x.h += y.h;
  return x;
}
template <int K>
Jet2<K>& operator-=(Jet2<K>& x, const Jet2<K>& y) {
  x.a -= y.a;
  x.g -= y.g;
  x.h -= y.h;
  return x;
}
template <int K>
Jet2<K> sqrt(const Jet2<K>& x) {
  const double s = std::sqrt(x.a);
  return x.Chain(s, 0.5 / s, -0.25 / (s * x.a));
}
template <int K>
Jet2<K> pow(const Jet2<K>& x, double e) {
  const double v = std::pow(x.a, e);
  return x.Chain(v, e * v / x.a, e * (e - 1) * v / (x.a * x.a));
}
template <int K>
Jet2<K> sin(const Jet2<K>& x) {
  const double s = std::sin(x.a), c = std::cos(x.a);
  return x.Chain(s, c, -s);
}
template <int K>
Jet2<K> cos(const Jet2<K>& x) {
  const double s = std::sin(x.a), c = std::cos(x.a);
  return x.Chain(c, -s, -c);
}
template <int K>
Jet2<K> exp(const Jet2<K>& x) {
  const double v = std::exp(x.a);
  return x.Chain(v, v, v);
}
template <int K>
Jet2<K> log(const Jet2<K>& x) {
  return x.Chain(std::log(x.a), 1.0 / x.a, -1.0 / (x.a * x.a));
}

// ---- scalar-generic helpers ------------------------------------------------------------------
inline double Value(double x) { return x; }
template <int K>
double Value(const Jet1<K>& x) {
  return x.a;
}
template <int K>
double Value(const Jet2<K>& x) {
  return x.a;
}

// x, a jet of A variables, as a jet of B >= A variables: its variable i becomes variable to[i].
template <int B, int A>
Jet2<B> Lift(const Jet2<A>& x, const std::array<int, static_cast<std::size_t>(A)>& to) {
  Jet2<B> out(x.a);
  for (int r = 0; r < A; ++r) {
    out.g[to[r]] = x.g[r];
    for (int c = 0; c <= r; ++c) {
      const int i = std::max(to[r], to[c]), j = std::min(to[r], to[c]);
      // Two variables mapped to one would add their mixed terms twice: `to` is one-to-one.
      out.h[Jet2<B>::Index(i, j)] = x.h[Jet2<A>::Index(r, c)];
    }
  }
  return out;
}

// The same lift of each component of a 3-vector of jets.
template <int B, int A>
V3<Jet2<B>> Lift(const V3<Jet2<A>>& x, const std::array<int, static_cast<std::size_t>(A)>& to) {
  return {Lift<B>(x.x, to), Lift<B>(x.y, to), Lift<B>(x.z, to)};
}

// Adds weight times x's Hessian into the symmetric K x K matrix `h`, its variable i at row and
// column to[i].
template <int A, int K>
void AddHessian(const Jet2<A>& x, double weight,
                const std::array<int, static_cast<std::size_t>(A)>& to,
                Eigen::Matrix<double, K, K>* h) {
  for (int r = 0; r < A; ++r) {
    for (int c = 0; c <= r; ++c) {
      const double v = weight * x.h[Jet2<A>::Index(r, c)];
      (*h)(to[r], to[c]) += v;
      if (r != c) (*h)(to[c], to[r]) += v;
    }
  }
}

// Smooth, conservative positive part: 0 <= PositivePart(c) <= max(c, 0), off by at most eps/2.
// Used where max(c, 0) would make the NLP non-differentiable (facet offsets of the AWS).
template <class T>
T SmoothPositivePart(const T& c, double eps) {
  using std::sqrt;
  return 0.5 * (c + sqrt(c * c + eps * eps) - eps);
}

}  // namespace mcdpr::ad
