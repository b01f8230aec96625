// SPDX-License-Identifier: BSD-3-Clause
// A minimal 3-vector on any scalar type (double or a Jet), for the templated model functions.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace mcdpr::ad {

template <class T>
struct V3 {
  T x, y, z;

  V3() : x(0.0), y(0.0), z(0.0) {}
  V3(const T& x_, const T& y_, const T& z_) : x(x_), y(y_), z(z_) {}
  static V3 From(const Eigen::Vector3d& v) { return V3(T(v.x()), T(v.y()), T(v.z())); }
};

template <class T>
V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T, class S>
V3<T> operator*(const V3<T>& a, const S& s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class T>
T Dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
T Dot(const V3<T>& a, const Eigen::Vector3d& b) {
  return a.x * b.x() + a.y * b.y() + a.z * b.z();
}
template <class T>
V3<T> Cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
T Norm(const V3<T>& a) {
  using std::sqrt;
  return sqrt(Dot(a, a));
}

}  // namespace mcdpr::ad
