// SPDX-License-Identifier: BSD-3-Clause
// The motion of the differential-drive formulation between two nodes, written once on any scalar
// type: the NLP constrains it (with exact derivatives through ad::Jet1, and the pose's Hessian in
// closed form, PoseHessian) and the motion profile samples the very same functions, so the
// plan and the commands cannot disagree.
//
// On an interval [t_k, t_k + h], with s = (t - t_k) / h in [0, 1]:
//   - every platform axis and every drive wheel's angular speed is the cubic Hermite polynomial of
//     its values and first derivatives at the two nodes (towr's node splines): C1 by construction,
//     and each constraint between the nodes touches only the interval's two nodes;
//   - a base drives along its heading theta at v = r (w_L + w_R) / 2 and turns at
//     omega = r (w_R - w_L) / b (r the wheel radius, b the wheel separation): no sideways motion;
//   - theta(t) = theta_k + integral of omega, exact (omega is a cubic);
//   - x(t) = x_k + integral of v cos(theta), y(t) = y_k + integral of v sin(theta), by composite
//     three-point Gauss-Legendre quadrature over QuadraturePanels(h, s) panels of [t_k, t]
//     (at most 0.43 um per interval for random wheel splines up to 20 rad/s and 25 rad/s^2 and
//     h <= 0.75 s, against a fine Runge-Kutta integration: test_drive.cpp).
// Bezier control points bound a cubic (its convex hull property): the wheel speed, the wheel
// acceleration and the base speed stay within their bounds at every instant when their control
// points do (BezierSpeed, BezierAcceleration).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "mcdpr/autodiff/jet.h"

namespace mcdpr::drive {

// Values and derivatives of one scalar at the two ends of an interval of length h.
template <class T>
struct HermiteEnds {
  T p0, v0, p1, v1;
};

// The coefficients of (p0, v0, p1, v1) in HermiteValue at s.
inline std::array<double, 4> HermiteValueBasis(double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {2 * s3 - 3 * s2 + 1, h * (s3 - 2 * s2 + s), 3 * s2 - 2 * s3, h * (s3 - s2)};
}

template <class T>
T HermiteValue(const HermiteEnds<T>& e, double h, double s) {
  const std::array<double, 4> c = HermiteValueBasis(h, s);
  return c[0] * e.p0 + c[1] * e.v0 + c[2] * e.p1 + c[3] * e.v1;
}

template <class T>
T HermiteRate(const HermiteEnds<T>& e, double h, double s) {
  const double s2 = s * s;
  return ((6 * s2 - 6 * s) / h) * (e.p0 - e.p1) + (3 * s2 - 4 * s + 1) * e.v0 +
         (3 * s2 - 2 * s) * e.v1;
}

template <class T>
T HermiteAcceleration(const HermiteEnds<T>& e, double h, double s) {
  return ((12 * s - 6) / (h * h)) * (e.p0 - e.p1) + ((6 * s - 4) / h) * e.v0 +
         ((6 * s - 2) / h) * e.v1;
}

// Integral over [0, s h]: h times the sum of these coefficients times (p0, v0, p1, v1).
inline std::array<double, 4> HermiteIntegralBasis(double h, double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  return {s4 / 2 - s3 + s, h * (s4 / 4 - 2 * s3 / 3 + s2 / 2), s3 - s4 / 2, h * (s4 / 4 - s3 / 3)};
}

template <class T>
T HermiteIntegral(const HermiteEnds<T>& e, double h, double s) {
  const std::array<double, 4> c = HermiteIntegralBasis(h, s);
  return h * (c[0] * e.p0 + c[1] * e.v0 + c[2] * e.p1 + c[3] * e.v1);
}

// The two inner Bezier control points of the cubic (the outer ones are p0 and p1).
template <class T>
T BezierInner(const HermiteEnds<T>& e, double h, int which) {
  return which == 0 ? e.p0 + (h / 3) * e.v0 : e.p1 - (h / 3) * e.v1;
}

// The middle Bernstein coefficient of the cubic's derivative (the outer ones are v0 and v1).
template <class T>
T BezierRateMiddle(const HermiteEnds<T>& e, double h) {
  return (3 / h) * (e.p1 - e.p0) - e.v0 - e.v1;
}

struct WheelGeometry {
  double radius = 0;      // m
  double separation = 0;  // m
};

// One base over one interval: its pose at the start and its wheels at both ends.
template <class T>
struct BaseInterval {
  T x, y, theta;               // at t_k: m, m, rad
  HermiteEnds<T> left, right;  // wheel speeds (rad/s) and accelerations (rad/s^2)
  HermiteEnds<T> Speed(const WheelGeometry& g) const {  // v, m/s and m/s^2
    const double c = 0.5 * g.radius;
    return {c * (left.p0 + right.p0), c * (left.v0 + right.v0), c * (left.p1 + right.p1),
            c * (left.v1 + right.v1)};
  }
  HermiteEnds<T> TurnRate(const WheelGeometry& g) const {  // omega, rad/s and rad/s^2
    const double c = g.radius / g.separation;
    return {c * (right.p0 - left.p0), c * (right.v0 - left.v0), c * (right.p1 - left.p1),
            c * (right.v1 - left.v1)};
  }
};

// Panels of the quadrature over [0, s h]: about one per 0.1 s, at least one, fixed by h and s
// alone so that the NLP and the motion profile integrate alike.
inline int QuadraturePanels(double h, double s) {
  return std::max(1, static_cast<int>(std::ceil(s * h / 0.1 - 1e-9)));
}

template <class T>
struct Pose2 {
  T x, y, theta;
};

// Calls f(at, weight) at each node of the quadrature over [0, s h]: `at` in units of h, `weight`
// in seconds, so that the integral of u over [0, s h] is the sum of weight * u(at).
template <class F>
void ForEachQuadratureNode(double h, double s, F&& f) {
  static constexpr double kNode[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
  static constexpr double kWeight[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const int panels = QuadraturePanels(h, s);
  const double width = s / panels;  // in units of s
  for (int k = 0; k < panels; ++k) {
    for (int q = 0; q < 3; ++q) f(width * (k + 0.5 + 0.5 * kNode[q]), 0.5 * width * h * kWeight[q]);
  }
}

// Calls f(at, weight, speed, heading) at each node of the pose's quadrature over [0, s h], for a
// base starting at heading `theta` with speed v and turn rate w (BaseInterval::Speed, TurnRate).
template <class T, class F>
void ForEachPoseNode(const T& theta, const HermiteEnds<T>& v, const HermiteEnds<T>& w, double h,
                     double s, F&& f) {
  ForEachQuadratureNode(h, s, [&](double at, double weight) {
    const T speed = HermiteValue(v, h, at);
    f(at, weight, speed, theta + HermiteIntegral(w, h, at));
  });
}

// The base pose at fraction s of the interval.
template <class T>
Pose2<T> PoseAt(const BaseInterval<T>& b, const WheelGeometry& g, double h, double s) {
  using std::cos;
  using std::sin;
  const HermiteEnds<T> v = b.Speed(g), w = b.TurnRate(g);
  Pose2<T> out{b.x, b.y, b.theta + HermiteIntegral(w, h, s)};
  if (s <= 0) return out;
  ForEachPoseNode(b.theta, v, w, h, s, [&](double, double weight, const T& speed, const T& theta) {
    out.x = out.x + weight * (speed * cos(theta));
    out.y = out.y + weight * (speed * sin(theta));
  });
  return out;
}

// PoseAt's weighted Hessian in closed form with respect to the interval's members that enter it
// nonlinearly: theta_k and the eight wheel ends, in the order (theta_k, left p0 v0 p1 v1, right
// p0 v0 p1 v1) (x and y enter with slope 1). At a quadrature node the speed v and the heading
// theta are affine in these members, with gradients c_v (0, H, H) and (1, -c_w Q, c_w Q): H and Q
// are the Hermite value and integral bases there, c_v = r / 2, c_w = r / b. So the Hessian is a
// few sums over the nodes of cos(theta) and sin(theta) times products of H and Q, assembled once
// per interval; ad::Jet2 through the quadrature, or outer products of the gradients at every
// node, cost several times more.
class PoseHessian {
 public:
  static constexpr int kMembers = 9;
  using Mat = Eigen::Matrix<double, kMembers, kMembers>;
  PoseHessian(const BaseInterval<double>& b, const WheelGeometry& g, double h, double s)
      : b_(b), g_(g), h_(h), s_(s) {}

  // wx d2x + wy d2y over the members (the heading is affine in them: no second derivatives).
  Mat Weighted(double wx, double wy) const {
    // The node sums of the cross term f' (grad v grad theta' + grad theta grad v') and of the
    // curvature term v f'' grad theta grad theta', f = wx cos(theta) + wy sin(theta).
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero(), r = p;
    Eigen::Vector4d pv = Eigen::Vector4d::Zero(), rv = pv;
    double r0 = 0;
    ForEachNode([&](const Node& n) {
      const double cross = n.weight * (wy * n.cos - wx * n.sin);
      const double curvature = -n.weight * n.speed * (wx * n.cos + wy * n.sin);
      p.noalias() += (cross * n.value_basis) * n.integral_basis.transpose();
      pv += cross * n.value_basis;
      r.noalias() += (curvature * n.integral_basis) * n.integral_basis.transpose();
      rv += curvature * n.integral_basis;
      r0 += curvature;
    });
    const double cv = 0.5 * g_.radius, cw = g_.radius / g_.separation;
    const Eigen::Matrix4d sym = cv * cw * (p + p.transpose());
    const Eigen::Matrix4d anti = cv * cw * (p - p.transpose()), rr = cw * cw * r;
    Mat c;
    c(0, 0) = r0;
    c.block<1, 4>(0, 1) = (cv * pv - cw * rv).transpose();
    c.block<1, 4>(0, 5) = (cv * pv + cw * rv).transpose();
    c.block<4, 4>(1, 1) = rr - sym;
    c.block<4, 4>(5, 5) = rr + sym;
    c.block<4, 4>(1, 5) = anti - rr;
    c.block<4, 1>(1, 0) = c.block<1, 4>(0, 1).transpose();
    c.block<4, 1>(5, 0) = c.block<1, 4>(0, 5).transpose();
    c.block<4, 4>(5, 1) = c.block<4, 4>(1, 5).transpose();
    return c;
  }

 private:
  struct Node {
    double weight, speed, cos, sin;
    Eigen::Vector4d value_basis, integral_basis;
  };
  // PoseAt's quadrature nodes, with its speed and heading there.
  template <class F>
  void ForEachNode(F&& f) const {
    if (s_ <= 0) return;
    ForEachPoseNode(b_.theta, b_.Speed(g_), b_.TurnRate(g_), h_, s_,
                    [&](double at, double weight, double speed, double theta) {
                      f(Node{weight, speed, std::cos(theta), std::sin(theta),
                             Eigen::Vector4d(HermiteValueBasis(h_, at).data()),
                             h_ * Eigen::Vector4d(HermiteIntegralBasis(h_, at).data())});
                    });
  }

  BaseInterval<double> b_;
  WheelGeometry g_;
  double h_, s_;
};

}  // namespace mcdpr::drive
