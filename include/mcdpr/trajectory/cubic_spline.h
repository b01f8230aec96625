// SPDX-License-Identifier: BSD-3-Clause
// A C2 cubic spline through values at increasing times, with zero first AND second derivatives at
// both ends (Section III.B of the paper).
//
// A cubic spline through n points has only two free end conditions. As in Biagiotti and
// Melchiorri, "Trajectory Planning for Automatic Machines and Robots", Sec. 4.4.4, two extra
// knots are added at the middle of the first and of the last interval; their values are free
// unknowns, which gives the two extra conditions needed for s' = s'' = 0 at both ends. The knot
// second derivatives and the two extra values come from one banded linear system.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mcdpr {

class CubicSpline {
 public:
  // times strictly increasing (s), values at those times; at least 2 points.
  // Throws std::invalid_argument otherwise.
  CubicSpline(const std::vector<double>& times, const std::vector<double>& values);

  double Value(double t) const { return Eval(t, 0); }
  double Derivative(double t) const { return Eval(t, 1); }
  double SecondDerivative(double t) const { return Eval(t, 2); }
  double start_time() const { return knots_.front(); }
  double end_time() const { return knots_.back(); }
  // All knots, the two extra ones included.
  const std::vector<double>& knots() const { return knots_; }

 private:
  // Derivative `order` (0, 1, 2) at t, clamped to the spline's time span.
  double Eval(double t, int order) const;

  std::vector<double> knots_;   // N + 2 knots
  std::vector<double> values_;  // value at each knot
  std::vector<double> second_;  // second derivative at each knot
};

}  // namespace mcdpr
