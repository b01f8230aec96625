// SPDX-License-Identifier: BSD-3-Clause
#include "figure_parts.h"

#include "mcdpr/model/configuration.h"
#include "mcdpr/model/geometry.h"

namespace mcdpr::plot {

// The frame with ticks and numbers (no x numbers for a panel above another) over the window.
void Frame(plstream& pl, bool x_numbers) {
  pl.col0(kBlack);
  pl.schr(0, 0.85);
  pl.syax(6, 0);  // plain numbers on the y axis, no "x10^-2" above it
  pl.box(x_numbers ? "bcnst" : "bcst", 0, 0, "bcnstv", 0, 0);
  pl.schr(0, 1.0);
}

// Light grid lines under the frame.
void GridAndFrame(plstream& pl, bool x_numbers) {
  pl.col0(kLightGrey);
  pl.width(0.5);
  pl.box("g", 0, 0, "g", 0, 0);
  pl.width(1.0);
  Frame(pl, x_numbers);
}

// One panel of a figure: the viewport rows y0..y1 (normalized page coordinates), a grid, the
// frame with ticks, and the labels (no x tick labels when xlabel is empty: a panel above another).
void Panel(Canvas& c, double y0, double y1, Range x, Range y, const std::string& xlabel,
           const std::string& ylabel, const std::string& title) {
  plstream& pl = c.pl();
  pl.vpor(kLeft, kRight, y0, y1);
  pl.wind(x.lo, x.hi, y.lo, y.hi);
  GridAndFrame(pl, !xlabel.empty());
  if (!xlabel.empty()) pl.mtex("b", 2.6, 0.5, 0.5, xlabel.c_str());
  pl.mtex("l", 4.6, 0.5, 0.5, ylabel.c_str());
  if (!title.empty()) {
    pl.schr(0, 1.1);
    pl.mtex("t", 2.0, 0.5, 0.5, title.c_str());
    pl.schr(0, 1.0);
  }
}

// Dotted vertical lines at the waypoint times; their names above the panel when `labelled`.
void WaypointTimes(Canvas& c, const Scenario& s, Range y, bool labelled, Range x) {
  for (const Waypoint& w : s.task.waypoints) {
    const double t = WaypointTime(s, w);
    c.VLine(t, y.lo, y.hi, kGrey, kDotted, 1.0);
    if (labelled && x.hi > x.lo) {
      c.pl().col0(kGrey);
      c.pl().schr(0, 0.75);
      c.pl().mtex("t", 0.5, (t - x.lo) / (x.hi - x.lo), 0.5, w.name.c_str());
      c.pl().schr(0, 1.0);
    }
  }
}

std::vector<double> Times(const std::vector<MotionSample>& samples) {
  std::vector<double> t;
  for (const MotionSample& m : samples) t.push_back(m.t);
  return t;
}

// Component k of the state (or of its velocity) along the samples.
std::vector<double> Component(const std::vector<MotionSample>& samples, int k, bool velocity) {
  std::vector<double> v;
  for (const MotionSample& m : samples) v.push_back(velocity ? m.v[k] : m.x[k]);
  return v;
}

// A closed polygon of the rectangle of half sizes (hx, hy) around c, its corners rounded with
// radius r (r = 0: the rectangle itself).
void RoundedRectangle(const Eigen::Vector2d& c, double hx, double hy, double r,
                      std::vector<double>& x, std::vector<double>& y) {
  x.clear();
  y.clear();
  const int arc = r > 0 ? 12 : 0;
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int q = 0; q < 4; ++q) {
    const double a0 = q * kPi / 2;
    for (int k = 0; k <= arc; ++k) {
      const double a = a0 + (arc ? k * (kPi / 2) / arc : 0);
      x.push_back(c.x() + sx[q] * hx + r * std::cos(a));
      y.push_back(c.y() + sy[q] * hy + r * std::sin(a));
    }
  }
  x.push_back(x.front());
  y.push_back(y.front());
}

void Circle(const Eigen::Vector2d& c, double r, std::vector<double>& x, std::vector<double>& y) {
  x.clear();
  y.clear();
  for (int k = 0; k <= 72; ++k) {
    x.push_back(c.x() + r * std::cos(2 * kPi * k / 72));
    y.push_back(c.y() + r * std::sin(2 * kPi * k / 72));
  }
}

// The keep-out outlines drawn: those of the largest base.
double LargestInflation(const Scenario& s) {
  double r = 0;
  for (const BaseSpec& b : s.robot.bases) r = std::max(r, Inflation(b, s.environment));
  return r;
}

// Tables and obstacles: filled (or outlined only, over a heat map), with their names, and their
// keep-out outlines inflated by `inflation` dashed.
void DrawFurniture(Canvas& c, const Environment& env, double inflation, bool filled) {
  plstream& pl = c.pl();
  std::vector<double> x, y;
  // Names at the centre of an obstacle, inside the lower edge of a table (its centre is often a
  // waypoint).
  const auto shape = [&](const std::string& name, const Eigen::Vector2d& center) {
    if (filled) {
      pl.col0(kFurniture);
      pl.fill(static_cast<PLINT>(x.size()), x.data(), y.data());
    }
    c.Line(x, y, kBlack, kSolid, filled ? 1.0 : 1.5);
    pl.col0(kBlack);
    pl.schr(0, 0.7);
    pl.ptex(center.x(), center.y(), 1, 0, 0.5, name.c_str());
    pl.schr(0, 1.0);
  };
  for (const Table& t : env.tables) {
    RoundedRectangle(t.center, t.size.x() / 2, t.size.y() / 2, 0, x, y);
    shape(t.name, t.center - Eigen::Vector2d(0, 0.35 * t.size.y()));
  }
  for (const Obstacle& o : env.obstacles) {
    Circle(o.center, o.radius, x, y);
    shape(o.name, o.center);
  }
  for (const Table& t : env.tables) {
    RoundedRectangle(t.center, t.size.x() / 2, t.size.y() / 2, inflation, x, y);
    c.Line(x, y, kGrey, kDashed, 1.0);
  }
  for (const Obstacle& o : env.obstacles) {
    Circle(o.center, o.radius + inflation, x, y);
    c.Line(x, y, kGrey, kDashed, 1.0);
  }
}

// Moving obstacles: the path of the centre (dashed) with the cylinder's outline where the path
// starts and ends, named with the times it moves between.
void DrawMovingObstacles(Canvas& c, const Environment& env) {
  plstream& pl = c.pl();
  std::vector<double> x, y;
  for (const MovingObstacle& o : env.moving_obstacles) {
    std::vector<double> px, py;
    for (const ObstacleWaypoint& w : o.path) {
      px.push_back(w.position.x());
      py.push_back(w.position.y());
    }
    c.Line(px, py, kRed, kDashed, 1.2);
    for (const ObstacleWaypoint* w : {&o.path.front(), &o.path.back()}) {
      Circle(w->position, o.radius, x, y);
      c.Line(x, y, kRed, kSolid, 1.2);
    }
    char label[96];
    std::snprintf(label, sizeof label, "%s (%.4g-%.4g s)", o.name.c_str(), o.path.front().t,
                  o.path.back().t);
    pl.col0(kRed);
    pl.schr(0, 0.7);
    // Named halfway along its path, which the floor shows when the ends are off it.
    const Eigen::Vector2d at = 0.5 * (o.path.front().position + o.path.back().position);
    pl.ptex(at.x() + 0.05, at.y(), 1, 0, 0, label);
    pl.schr(0, 1.0);
  }
}

void DrawFloor(Canvas& c, const Environment& env) {
  std::vector<double> x, y;
  const Eigen::Vector2d center = (env.floor_min + env.floor_max) / 2;
  const Eigen::Vector2d half = (env.floor_max - env.floor_min) / 2;
  RoundedRectangle(center, half.x(), half.y(), 0, x, y);
  c.Line(x, y, kGrey, kSolid, 2.0);
}

// The frame of a top view with equal scales on both axes, fitted into the plotting area.
void TopView(Canvas& c, Range x, Range y, const std::string& title) {
  plstream& pl = c.pl();
  pl.vpas(kLeft - 0.02, kRight, 0.1, 0.9, (y.hi - y.lo) / (x.hi - x.lo));
  pl.wind(x.lo, x.hi, y.lo, y.hi);
  GridAndFrame(pl, true);
  pl.mtex("b", 2.6, 0.5, 0.5, "x (m)");
  pl.mtex("l", 4.0, 0.5, 0.5, "y (m)");
  pl.schr(0, 1.1);
  pl.mtex("t", 1.5, 0.5, 0.5, title.c_str());
  pl.schr(0, 1.0);
}

Range FloorRange(const Environment& env, int axis) {
  Range r;
  r.Add(env.floor_min[axis]);
  r.Add(env.floor_max[axis]);
  return r;
}

}  // namespace mcdpr::plot
