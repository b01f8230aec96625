// SPDX-License-Identifier: BSD-3-Clause
// Internal: the element functions of the differential-drive blocks (drive_transcription.h). Each
// is a template on the scalar type, so ElementComponent derives its exact Jacobian and Hessian.
#pragma once

#include <string>
#include <vector>

#include "mcdpr/kinematics/drive_kinematics.h"
#include "mcdpr/nlp/element_component.h"
#include "mcdpr/planning/drive_transcription.h"

namespace mcdpr::detail {

inline std::string IntervalName(int k) {
  return "steps " + std::to_string(k + 1) + "-" + std::to_string(k + 2);
}
inline const char* AxisName(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

// One platform axis over interval k: variables P_k, V_k, P_k+1, V_k+1 (in that order).
inline void PlatformEnds(const DriveLayout& l, int k, int axis, int* index) {
  index[0] = l.Position(k, axis);
  index[1] = l.Velocity(k, axis);
  index[2] = l.Position(k + 1, axis);
  index[3] = l.Velocity(k + 1, axis);
}
template <class T>
drive::HermiteEnds<T> Ends(const T* v) {
  return {v[0], v[1], v[2], v[3]};
}

// The platform acceleration is continuous at the inner nodes: the end of interval i - 1 meets
// the start of interval i (element (i, axis), i = 1 .. N-2).
struct PlatformC2Element {
  static constexpr int kVars = 6;
  static constexpr bool kLinear = true;
  DriveLayout layout;
  int num_elements() const { return (layout.num_nodes - 2) * 3; }
  int rows_per_element() const { return 1; }
  int Node(int e) const { return 1 + e / 3; }
  void Variables(int e, int* index) const {
    PlatformEnds(layout, Node(e) - 1, e % 3, index);
    index[4] = layout.Position(Node(e) + 1, e % 3);
    index[5] = layout.Velocity(Node(e) + 1, e % 3);
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = *hi = 0; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    const drive::HermiteEnds<T> before{v[0], v[1], v[2], v[3]}, after{v[2], v[3], v[4], v[5]};
    out[0] = drive::HermiteAcceleration(before, layout.Length(Node(e) - 1), 1.0) -
             drive::HermiteAcceleration(after, layout.Length(Node(e)), 0.0);
  }
  std::string Label(int e, int) const {
    return "step " + std::to_string(Node(e) + 1) + ": platform acceleration along " +
           AxisName(e % 3) + " continuous";
  }
};

// The platform acceleration at the start and at the end: zero for a motion from rest to rest,
// the measured or the reference one for a replan's (elements: end 0/1 times 3 axes).
struct PlatformEndAccelerationElement {
  static constexpr int kVars = 4;
  static constexpr bool kLinear = true;
  DriveLayout layout;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();  // m/s^2
  int num_elements() const { return 6; }
  int rows_per_element() const { return 1; }
  int Interval(int e) const { return e < 3 ? 0 : layout.num_nodes - 2; }
  void Variables(int e, int* index) const { PlatformEnds(layout, Interval(e), e % 3, index); }
  void RowBounds(int e, int, double* lo, double* hi) const {
    *lo = *hi = e < 3 ? start[e] : end[e - 3];
  }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    out[0] = drive::HermiteAcceleration(Ends(v), layout.Length(Interval(e)), e < 3 ? 0.0 : 1.0);
  }
  std::string Label(int e, int) const {
    return std::string(e < 3 ? "start" : "end") + ": platform acceleration along " +
           AxisName(e % 3);
  }
};

// |v_axis| <= max_speed between the nodes: the middle Bernstein coefficient of the velocity
// (the outer ones are the node velocities, bounded as variables).
struct PlatformSpeedElement {
  static constexpr int kVars = 4;
  static constexpr bool kLinear = true;
  DriveLayout layout;
  std::vector<double> bound;  // per element (interval k, axis)
  int num_elements() const { return (layout.num_nodes - 1) * 3; }
  int rows_per_element() const { return 1; }
  void Variables(int e, int* index) const { PlatformEnds(layout, e / 3, e % 3, index); }
  void RowBounds(int e, int, double* lo, double* hi) const { *lo = -bound[e], *hi = bound[e]; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    out[0] = drive::BezierRateMiddle(Ends(v), layout.Length(e / 3));
  }
  std::string Label(int e, int) const {
    return IntervalName(e / 3) + ": platform speed along " + AxisName(e % 3);
  }
};

// An interior point's platform is on the interval's spline (element (point, axis)).
struct PlatformInteriorElement {
  static constexpr int kVars = 5;
  static constexpr bool kLinear = true;
  DriveLayout layout;
  int first_point() const { return layout.num_nodes - 1; }
  int num_elements() const { return (layout.num_points() - first_point()) * 3; }
  int rows_per_element() const { return 1; }
  int Point(int e) const { return first_point() + e / 3; }
  void Variables(int e, int* index) const {
    PlatformEnds(layout, layout.IntervalOf(Point(e)), e % 3, index);
    index[4] = layout.PlatformVar(Point(e), e % 3);
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = *hi = 0; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    out[0] = v[4] - drive::HermiteValue(Ends(v), layout.Length(layout.IntervalOf(Point(e))),
                                        layout.FractionOf(Point(e)));
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": platform " + AxisName(e % 3) + " on its spline";
  }
};

// Base j's pose integrated over interval k from its wheels (drive_kinematics.h) equals the
// target's: each interior point's, then node k + 1's (element (base, interval, target)).
// Variables: pose at k (3), wheels at k (4), wheels at k+1 (4), the target's x, y, theta (3).
struct BasePathElement {
  static constexpr int kVars = 14;
  static constexpr int kMaxRows = 3;
  DriveLayout layout;
  std::vector<drive::WheelGeometry> geometry;  // per base
  // The uniform targets (every interval's interior points, then its end node) come first, base
  // by base; then each base's check points.
  int targets() const { return layout.interior + 1; }
  int num_uniform() const { return layout.num_bases * (layout.num_nodes - 1) * targets(); }
  int num_checks() const { return static_cast<int>(layout.checks.size()); }
  int num_elements() const { return num_uniform() + layout.num_bases * num_checks(); }
  int rows_per_element() const { return 3; }
  int Base(int e) const {
    return e < num_uniform() ? e / ((layout.num_nodes - 1) * targets())
                             : (e - num_uniform()) / num_checks();
  }
  int Interval(int e) const {
    return e < num_uniform() ? (e / targets()) % (layout.num_nodes - 1)
                             : layout.checks[(e - num_uniform()) % num_checks()].interval;
  }
  // The target point, or -1 for the interval's end node.
  int TargetPoint(int e) const {
    if (e >= num_uniform()) return layout.num_uniform_points() + (e - num_uniform()) % num_checks();
    const int m = e % targets();
    return m == layout.interior ? -1 : layout.InteriorPoint(Interval(e), m);
  }
  double Fraction(int e) const {
    const int q = TargetPoint(e);
    return q < 0 ? 1.0 : layout.FractionOf(q);
  }
  void Variables(int e, int* index) const {
    const int j = Base(e), k = Interval(e), q = TargetPoint(e);
    for (int c = 0; c < 3; ++c) index[c] = layout.Pose(k, j, c);
    for (int w = 0; w < 4; ++w) {
      index[3 + w] = layout.WheelVar(k, j, DriveLayout::Wheel(w));
      index[7 + w] = layout.WheelVar(k + 1, j, DriveLayout::Wheel(w));
    }
    if (q < 0) {
      for (int c = 0; c < 3; ++c) index[11 + c] = layout.Pose(k + 1, j, c);
    } else {
      for (int a = 0; a < 2; ++a) index[11 + a] = layout.BaseVar(q, j, a);
      index[13] = layout.HeadingVar(q, j);
    }
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = *hi = 0; }
  template <class T>
  static drive::BaseInterval<T> IntervalFrom(const T* v) {
    return {v[0], v[1], v[2], {v[3], v[5], v[7], v[9]}, {v[4], v[6], v[8], v[10]}};
  }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    const drive::Pose2<T> pose =
        drive::PoseAt(IntervalFrom(v), geometry[Base(e)], layout.Length(Interval(e)), Fraction(e));
    out[0] = v[11] - pose.x;
    out[1] = v[12] - pose.y;
    out[2] = v[13] - pose.theta;
  }
  // The outputs are affine in x, y (v[0], v[1]) and the target (v[11..13]): only the heading and
  // the eight wheel ends, drive::PoseHessian's members at kMember, have second derivatives
  // (in closed form).
  static constexpr std::array<int, drive::PoseHessian::kMembers> kMember = {2, 3, 5, 7, 9,
                                                                            4, 6, 8, 10};
  void WeightedHessian(int e, const double* v, const double* w,
                       Eigen::Matrix<double, kVars, kVars>* hessian) const {
    const drive::PoseHessian::Mat c = drive::PoseHessian(IntervalFrom(v), geometry[Base(e)],
                                                         layout.Length(Interval(e)), Fraction(e))
                                          .Weighted(w[0], w[1]);
    hessian->setZero();
    for (int a = 0; a < drive::PoseHessian::kMembers; ++a) {
      for (int b = 0; b < drive::PoseHessian::kMembers; ++b)
        (*hessian)(kMember[a], kMember[b]) = -c(a, b);
    }
  }
  std::string Label(int e, int r) const {
    const char* what[3] = {"x", "y", "heading"};
    const int q = TargetPoint(e);
    const std::string at = q < 0 ? "step " + std::to_string(Interval(e) + 2) : layout.PointName(q);
    return at + ": base " + std::to_string(Base(e) + 1) + " " + what[r] + " driven by its wheels";
  }
};

// The wheel and base speed bounds at every instant of interval k (element (base, interval)):
// rows 0-3 the inner control points of the left and right wheel speeds, 4-5 the middle
// coefficient of each wheel acceleration, 6-8 the first three control points of the base speed
// v (the last one is the next interval's first; at the last node the wheels are at rest).
struct WheelBoundsElement {
  static constexpr int kVars = 8;
  static constexpr int kMaxRows = 9;
  static constexpr bool kLinear = true;
  DriveLayout layout;
  std::vector<BaseSpec> bases;
  std::vector<double> speed_bound;  // per element: max_speed (base), tightened
  int num_elements() const { return layout.num_bases * (layout.num_nodes - 1); }
  int rows_per_element() const { return 9; }
  int Base(int e) const { return e / (layout.num_nodes - 1); }
  int Interval(int e) const { return e % (layout.num_nodes - 1); }
  void Variables(int e, int* index) const {
    for (int w = 0; w < 4; ++w) {
      index[w] = layout.WheelVar(Interval(e), Base(e), DriveLayout::Wheel(w));
      index[4 + w] = layout.WheelVar(Interval(e) + 1, Base(e), DriveLayout::Wheel(w));
    }
  }
  void RowBounds(int e, int r, double* lo, double* hi) const {
    const BaseSpec& b = bases[Base(e)];
    const double bound = r < 4   ? b.max_wheel_speed
                         : r < 6 ? b.max_wheel_acceleration
                                 : speed_bound[e];
    *lo = -bound;
    *hi = bound;
  }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    const double h = layout.Length(Interval(e));
    const drive::HermiteEnds<T> left{v[0], v[2], v[4], v[6]}, right{v[1], v[3], v[5], v[7]};
    out[0] = drive::BezierInner(left, h, 0);
    out[1] = drive::BezierInner(left, h, 1);
    out[2] = drive::BezierInner(right, h, 0);
    out[3] = drive::BezierInner(right, h, 1);
    out[4] = drive::BezierRateMiddle(left, h);
    out[5] = drive::BezierRateMiddle(right, h);
    const double c = 0.5 * bases[Base(e)].wheel_radius;
    out[6] = c * (left.p0 + right.p0);
    out[7] = c * (out[0] + out[2]);
    out[8] = c * (out[1] + out[3]);
  }
  std::string Label(int e, int r) const {
    const char* what[9] = {"left wheel speed",  "left wheel speed",  "right wheel speed",
                           "right wheel speed", "left wheel accel.", "right wheel accel.",
                           "base speed",        "base speed",        "base speed"};
    return IntervalName(Interval(e)) + ": base " + std::to_string(Base(e) + 1) + " " + what[r] +
           " bound";
  }
};

// k2 |b_j,i - b_j,i-1|^2 over the node positions (Eq. 13, second term), element (node i >= 1, j).
struct DriveBaseMotionCostElement {
  static constexpr int kVars = 4;
  DriveLayout layout;
  double weight;
  int num_elements() const { return (layout.num_nodes - 1) * layout.num_bases; }
  int rows_per_element() const { return 1; }
  int Node(int e) const { return 1 + e / layout.num_bases; }
  int Base(int e) const { return e % layout.num_bases; }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 2; ++a) {
      index[a] = layout.Pose(Node(e), Base(e), a);
      index[2 + a] = layout.Pose(Node(e) - 1, Base(e), a);
    }
  }
  void RowBounds(int, int, double*, double*) const {}
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    const T dx = v[0] - v[2], dy = v[1] - v[3];
    out[0] = weight * (dx * dx + dy * dy);
  }
  std::string Label(int e, int) const {
    return "step " + std::to_string(Node(e) + 1) + ": base motion cost";
  }
};

// A replan's cost (replanner.h): weight (|P_i - P_ref,i|^2 + sum_j |b_j,i - b_ref,j,i|^2 +
// (theta_j,i - theta_ref,j,i)^2) at every node i >= 1 (m and rad): the horizon keeps to the
// motion it revises, headings included, and leaves it where it must. Element (node i >= 1, c):
// c = 0 the platform, c = 1 + j base j's pose.
struct ReferenceTrackingCostElement {
  static constexpr int kVars = 3;
  DriveLayout layout;
  double weight;
  std::vector<Eigen::VectorXd> reference;  // per node, model/configuration.h
  int num_elements() const { return (layout.num_nodes - 1) * (1 + layout.num_bases); }
  int rows_per_element() const { return 1; }
  int Node(int e) const { return 1 + e / (1 + layout.num_bases); }
  int Part(int e) const { return e % (1 + layout.num_bases); }
  void Variables(int e, int* index) const {
    const int i = Node(e), c = Part(e);
    for (int a = 0; a < 3; ++a)
      index[a] = c == 0 ? layout.Position(i, a) : layout.Pose(i, c - 1, a);
  }
  void RowBounds(int, int, double*, double*) const {}
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    const Eigen::VectorXd& r = reference[Node(e)];
    const int c = Part(e);
    const int at = c == 0 ? Config::Platform(0) : Config::Base(c - 1);  // x, y, then z or theta
    const T d0 = v[0] - r[at], d1 = v[1] - r[at + 1], d2 = v[2] - r[at + 2];
    out[0] = weight * (d0 * d0 + d1 * d1 + d2 * d2);
  }
  std::string Label(int e, int) const {
    return "step " + std::to_string(Node(e) + 1) + ": tracking cost";
  }
};

// weight dt (a_L^2 + a_R^2) at every node and base: a resting base's heading is then defined.
struct WheelEffortCostElement {
  static constexpr int kVars = 2;
  DriveLayout layout;
  double weight;
  int num_elements() const { return layout.num_nodes * layout.num_bases; }
  int rows_per_element() const { return 1; }
  void Variables(int e, int* index) const {
    const int i = e / layout.num_bases, j = e % layout.num_bases;
    index[0] = layout.WheelVar(i, j, DriveLayout::kLeftAcceleration);
    index[1] = layout.WheelVar(i, j, DriveLayout::kRightAcceleration);
  }
  void RowBounds(int, int, double*, double*) const {}
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    out[0] = (weight * layout.dt) * (v[0] * v[0] + v[1] * v[1]);
  }
  std::string Label(int e, int) const {
    return "step " + std::to_string(e / layout.num_bases + 1) + ": wheel effort";
  }
};

}  // namespace mcdpr::detail
