// SPDX-License-Identifier: BSD-3-Clause
// Internal to mcdpr::plot: the panels, ranges and scene parts (floor, furniture, obstacles) that
// the figures share.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "canvas.h"
#include "mcdpr/model/scenario.h"
#include "mcdpr/trajectory/motion_profile.h"

namespace mcdpr::plot {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLeft = kPlotLeft, kRight = kPlotRight;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();

  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void Add(const std::vector<double>& v) {
    for (double x : v) Add(x);
  }
  // Widened by `fraction` of the span on both sides (a flat or empty range gets a unit span).
  Range Padded(double fraction) const {
    Range r = *this;
    if (!(r.hi >= r.lo)) r = {0, 1};
    if (r.hi - r.lo < 1e-12) {
      r.lo -= 0.5;
      r.hi += 0.5;
    }
    const double pad = fraction * (r.hi - r.lo);
    return {r.lo - pad, r.hi + pad};
  }
};

// The frame with ticks and numbers (no x numbers for a panel above another) over the window.
void Frame(plstream& pl, bool x_numbers = true);

// Light grid lines under the frame.
void GridAndFrame(plstream& pl, bool x_numbers);

// One panel of a figure: the viewport rows y0..y1 (normalized page coordinates), a grid, the
// frame with ticks, and the labels (no x tick labels when xlabel is empty: a panel above another).
void Panel(Canvas& c, double y0, double y1, Range x, Range y, const std::string& xlabel,
           const std::string& ylabel, const std::string& title);

inline double WaypointTime(const Scenario& s, const Waypoint& w) {
  return (w.step - 1) * s.task.dt;
}

// Dotted vertical lines at the waypoint times; their names above the panel when `labelled`.
void WaypointTimes(Canvas& c, const Scenario& s, Range y, bool labelled, Range x);

std::vector<double> Times(const std::vector<MotionSample>& samples);

// Component k of the state (or of its velocity) along the samples.
std::vector<double> Component(const std::vector<MotionSample>& samples, int k, bool velocity);

// A closed polygon of the rectangle of half sizes (hx, hy) around c, its corners rounded with
// radius r (r = 0: the rectangle itself).
void RoundedRectangle(const Eigen::Vector2d& c, double hx, double hy, double r,
                      std::vector<double>& x, std::vector<double>& y);

void Circle(const Eigen::Vector2d& c, double r, std::vector<double>& x, std::vector<double>& y);

// The keep-out outlines drawn: those of the largest base.
double LargestInflation(const Scenario& s);

// Tables and obstacles: filled (or outlined only, over a heat map), with their names, and their
// keep-out outlines inflated by `inflation` dashed.
void DrawFurniture(Canvas& c, const Environment& env, double inflation, bool filled);

// Moving obstacles: the path of the centre (dashed) with the cylinder's outline where the path
// starts and ends, named with the times it moves between.
void DrawMovingObstacles(Canvas& c, const Environment& env);

void DrawFloor(Canvas& c, const Environment& env);

// The frame of a top view with equal scales on both axes, fitted into the plotting area.
void TopView(Canvas& c, Range x, Range y, const std::string& title);

Range FloorRange(const Environment& env, int axis);

}  // namespace mcdpr::plot
