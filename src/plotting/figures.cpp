// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/plotting/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "canvas.h"
#include "mcdpr/model/configuration.h"
#include "mcdpr/model/geometry.h"

namespace mcdpr::plot {
namespace {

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
void Frame(plstream& pl, bool x_numbers = true) {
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

double WaypointTime(const Scenario& s, const Waypoint& w) { return (w.step - 1) * s.task.dt; }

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

}  // namespace

std::vector<std::string> PlotPaths(const Scenario& s, const Plan& plan,
                                   const std::vector<MotionSample>& samples,
                                   const std::string& stem) {
  const int p = s.robot.num_bases();
  // Every path as (x, y) polylines: the motion when there is one, else the nodes.
  std::vector<std::vector<double>> px(p + 1), py(p + 1);
  const auto add = [&](const Eigen::VectorXd& x) {
    px[0].push_back(x[0]);
    py[0].push_back(x[1]);
    for (int j = 0; j < p; ++j) {
      px[j + 1].push_back(x[Config::Base(j, 0)]);
      py[j + 1].push_back(x[Config::Base(j, 1)]);
    }
  };
  if (!samples.empty()) {
    for (const MotionSample& m : samples) add(m.x);
  } else {
    for (const Eigen::VectorXd& x : plan.nodes) add(x);
  }
  Range xr = FloorRange(s.environment, 0), yr = FloorRange(s.environment, 1);
  for (int k = 0; k <= p; ++k) {
    xr.Add(px[k]);
    yr.Add(py[k]);
  }
  const double pad = 0.04 * std::max(xr.hi - xr.lo, yr.hi - yr.lo);
  xr = {xr.lo - pad, xr.hi + pad};
  yr = {yr.lo - pad, yr.hi + pad};
  return RenderFigure(stem, {}, [&](Canvas& c) {
    plstream& pl = c.pl();
    TopView(c, xr, yr, s.name + ": paths, top view");
    DrawFloor(c, s.environment);
    DrawFurniture(c, s.environment, LargestInflation(s), true);
    DrawMovingObstacles(c, s.environment);
    // The formation at the start and at every waypoint's node.
    std::vector<int> formation_nodes;
    if (!plan.nodes.empty()) formation_nodes.push_back(0);
    for (const Waypoint& w : s.task.waypoints) {
      if (w.step >= 1 && w.step <= static_cast<int>(plan.nodes.size())) {
        formation_nodes.push_back(w.step - 1);
      }
    }
    for (int i : formation_nodes) {
      const Eigen::VectorXd& x = plan.nodes[i];
      std::vector<double> fx, fy;
      for (int j = 0; j <= p; ++j) {
        fx.push_back(x[Config::Base(j % p, 0)]);
        fy.push_back(x[Config::Base(j % p, 1)]);
      }
      c.Line(fx, fy, kGrey, kDotted, 1.2);
      for (int j = 0; j < p; ++j) {
        c.Line({x[Config::Base(j, 0)], x[0]}, {x[Config::Base(j, 1)], x[1]}, kGrey, kSolid, 0.8);
      }
    }
    for (int j = 0; j < p; ++j) {
      const int color = SeriesColor(j);
      c.Line(px[j + 1], py[j + 1], color, kSolid, 2.5);
      c.Markers({px[j + 1].front()}, {py[j + 1].front()}, color, kCircle, 1.4);
      c.Markers({px[j + 1].back()}, {py[j + 1].back()}, color, kSquare, 1.2);
      pl.col0(color);
      pl.schr(0, 0.8);
      // The base's name beside its start, on the side away from the platform.
      const double dx = px[j + 1].front() - px[0].front();
      pl.ptex(px[j + 1].front() + (dx >= 0 ? 0.6 : -0.6) * pad, py[j + 1].front() - 0.6 * pad, 1, 0,
              dx >= 0 ? 0.0 : 1.0, s.robot.bases[j].name.c_str());
      pl.schr(0, 1.0);
    }
    c.Line(px[0], py[0], kBlack, kSolid, 2.0);
    c.Markers({px[0].front()}, {py[0].front()}, kBlack, kCircle, 1.4);
    for (const Waypoint& w : s.task.waypoints) {
      c.Markers({w.position.x()}, {w.position.y()}, kRed, kDiamond, 1.3);
      pl.col0(kRed);
      pl.schr(0, 0.85);
      pl.ptex(w.position.x() + 0.5 * pad, w.position.y() + 0.5 * pad, 1, 0, 0, w.name.c_str());
      pl.schr(0, 1.0);
    }
    std::vector<LegendEntry> legend;
    for (int j = 0; j < p; ++j) {
      legend.push_back({"base " + s.robot.bases[j].name, SeriesColor(j), kSolid, 2.5, ""});
    }
    legend.push_back({"platform P", kBlack, kSolid, 2.0, ""});
    legend.push_back({"waypoint", kRed, 0, 1, kDiamond});
    legend.push_back({"start", kBlack, 0, 1, kCircle});
    legend.push_back({"end", kBlack, 0, 1, kSquare});
    legend.push_back({"formation", kGrey, kDotted, 1.2, ""});
    legend.push_back({"cables", kGrey, kSolid, 0.8, ""});
    legend.push_back({"keep-out (inflated)", kGrey, kDashed, 1.0, ""});
    if (!s.environment.moving_obstacles.empty())
      legend.push_back({"moving obstacle path", kRed, kDashed, 1.2, ""});
    c.Legend(legend, true);
  });
}

std::vector<std::string> PlotVelocities(const Scenario& s, const std::vector<MotionSample>& samples,
                                        const std::string& stem) {
  const int p = s.robot.num_bases();
  const std::vector<double> t = Times(samples);
  Range tr;
  tr.Add(t);
  if (!(tr.hi > tr.lo)) tr = {0, 1};
  const double vp = s.planner.max_speed_platform, vb = s.planner.max_speed_base;
  Range top, bottom;
  top.Add({-vp, vp});
  bottom.Add({-vb, vb});
  for (int k = 0; k < 3; ++k) top.Add(Component(samples, k, true));
  for (int j = 0; j < p; ++j) {
    for (int a = 0; a < 2; ++a) bottom.Add(Component(samples, Config::Base(j, a), true));
  }
  top = top.Padded(0.08);
  bottom = bottom.Padded(0.08);
  return RenderFigure(stem, {}, [&](Canvas& c) {
    Panel(c, 0.54, 0.90, tr, top, "", "platform velocity (m/s)", s.name + ": velocity profiles");
    WaypointTimes(c, s, top, true, tr);
    c.HLine(vp, tr.lo, tr.hi, kRed, kDashed);
    c.HLine(-vp, tr.lo, tr.hi, kRed, kDashed);
    const char* axes[3] = {"v#dx#u", "v#dy#u", "v#dz#u"};
    std::vector<LegendEntry> legend;
    for (int k = 0; k < 3; ++k) {
      c.Line(t, Component(samples, k, true), SeriesColor(k), kSolid, 2.0);
      legend.push_back({axes[k], SeriesColor(k), kSolid, 2.0, ""});
    }
    legend.push_back({"max_speed", kRed, kDashed, 1.0, ""});
    c.Legend(legend, true);

    Panel(c, 0.10, 0.46, tr, bottom, "t (s)", "base velocity (m/s)", "");
    WaypointTimes(c, s, bottom, false, tr);
    c.HLine(vb, tr.lo, tr.hi, kRed, kDashed);
    c.HLine(-vb, tr.lo, tr.hi, kRed, kDashed);
    legend.clear();
    for (int j = 0; j < p; ++j) {
      c.Line(t, Component(samples, Config::Base(j, 0), true), SeriesColor(j), kSolid, 1.8);
      c.Line(t, Component(samples, Config::Base(j, 1), true), SeriesColor(j), kDashed, 1.8);
      legend.push_back({s.robot.bases[j].name, SeriesColor(j), kSolid, 1.8, ""});
    }
    legend.push_back({"v#dx#u (solid)", kBlack, kSolid, 1.0, ""});
    legend.push_back({"v#dy#u (dashed)", kBlack, kDashed, 1.0, ""});
    legend.push_back({"max_speed", kRed, kDashed, 1.0, ""});
    c.Legend(legend, true);
  });
}

std::vector<std::string> PlotMargin(const Scenario& s, const Plan& plan,
                                    const std::vector<CommandSample>& commands,
                                    const std::string& stem) {
  const int p = s.robot.num_bases();
  // Along the motion: mu and the tension vector nearest the middle of the intervals.
  std::vector<double> t, mu;
  std::vector<std::vector<double>> tension(p);
  for (const CommandSample& c : commands) {
    t.push_back(c.t);
    mu.push_back(c.capacity_margin);
    for (int j = 0; j < p; ++j) {
      tension[j].push_back(c.tensions.size() == p ? c.tensions[j]
                                                  : std::numeric_limits<double>::quiet_NaN());
    }
  }
  std::vector<double> node_t, node_mu;
  std::vector<std::vector<double>> node_tension(p);
  for (std::size_t i = 0; i < plan.nodes.size(); ++i) {
    node_t.push_back(static_cast<double>(i) * plan.dt);
    node_mu.push_back(i < plan.margins.size() ? plan.margins[i] : 0.0);
    for (int j = 0; j < p; ++j) {
      node_tension[j].push_back(i < plan.tensions.size() && plan.tensions[i].size() == p
                                    ? plan.tensions[i][j]
                                    : std::numeric_limits<double>::quiet_NaN());
    }
  }
  Range tr;
  tr.Add(t);
  tr.Add(node_t);
  if (!(tr.hi > tr.lo)) tr = {0, 1};
  Range mr, fr;
  mr.Add(0.0);
  mr.Add(mu);
  mr.Add(node_mu);
  fr.Add({s.robot.cables.tension_min, s.robot.cables.tension_max});
  for (int j = 0; j < p; ++j) {
    fr.Add(tension[j]);
    fr.Add(node_tension[j]);
  }
  mr = mr.Padded(0.08);
  fr = fr.Padded(0.08);
  // NaN breaks a line: draw each finite run on its own.
  const auto finite_runs = [&](Canvas& c, const std::vector<double>& x,
                               const std::vector<double>& y, int color, double width) {
    std::vector<double> rx, ry;
    for (std::size_t k = 0; k <= x.size(); ++k) {
      if (k < x.size() && std::isfinite(y[k])) {
        rx.push_back(x[k]);
        ry.push_back(y[k]);
      } else {
        c.Line(rx, ry, color, kSolid, width);
        rx.clear();
        ry.clear();
      }
    }
  };
  return RenderFigure(stem, {}, [&](Canvas& c) {
    Panel(c, 0.54, 0.90, tr, mr, "", "capacity margin #gm (N)",
          s.name + ": capacity margin and cable tensions");
    WaypointTimes(c, s, mr, true, tr);
    c.HLine(0, tr.lo, tr.hi, kRed, kDashed, 1.2);
    finite_runs(c, t, mu, SeriesColor(0), 2.0);
    c.Markers(node_t, node_mu, SeriesColor(0), kDisc, 0.45);
    c.Legend({{"#gm along the motion", SeriesColor(0), kSolid, 2.0, ""},
              {"#gm at the nodes", SeriesColor(0), 0, 1, kDisc},
              {"#gm = 0", kRed, kDashed, 1.2, ""}},
             true);

    Panel(c, 0.10, 0.46, tr, fr, "t (s)", "cable tension (N)", "");
    WaypointTimes(c, s, fr, false, tr);
    c.HLine(s.robot.cables.tension_max, tr.lo, tr.hi, kRed, kDashed, 1.2);
    c.HLine(s.robot.cables.tension_min, tr.lo, tr.hi, kRed, kDotted, 1.2);
    std::vector<LegendEntry> legend;
    for (int j = 0; j < p; ++j) {
      finite_runs(c, t, tension[j], SeriesColor(j), 1.8);
      c.Markers(node_t, node_tension[j], SeriesColor(j), kDisc, 0.4);
      legend.push_back({"t#d" + std::to_string(j + 1) + "#u (" + s.robot.bases[j].name + ")",
                        SeriesColor(j), kSolid, 1.8, ""});
    }
    legend.push_back({"tension_max", kRed, kDashed, 1.2, ""});
    legend.push_back({"tension_min", kRed, kDotted, 1.2, ""});
    c.Legend(legend, true);
  });
}

std::vector<std::string> PlotComparison(const Scenario& s,
                                        const std::vector<ComparedMetrics>& plans,
                                        const std::string& stem) {
  const int p = s.robot.num_bases();
  Range xr, yr;
  yr.Add(0.0);
  std::vector<std::vector<double>> steps(plans.size()), total(plans.size());
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const PlanMetrics& m = plans[k].metrics;
    for (std::size_t i = 0; i < m.base_distance.size(); ++i) {
      steps[k].push_back(static_cast<double>(i + 1));
      double sum = 0;
      for (double d : m.base_distance[i]) sum += d;
      total[k].push_back(sum);
    }
    xr.Add(steps[k]);
    yr.Add(total[k]);
  }
  yr = {0, yr.Padded(0.05).hi};
  if (!(xr.hi > xr.lo)) xr = {1, 2};
  return RenderFigure(stem, {}, [&](Canvas& c) {
    Panel(c, 0.10, 0.90, xr, yr, "step i", "cumulative base path length (m)",
          s.name + ": path length of the bases (thick: all bases)");
    std::vector<LegendEntry> legend;
    for (std::size_t k = 0; k < plans.size(); ++k) {
      const int color = SeriesColor(static_cast<int>(k));
      const PlanMetrics& m = plans[k].metrics;
      for (int j = 0; j < p; ++j) {
        std::vector<double> d;
        for (const std::vector<double>& row : m.base_distance) d.push_back(row[j]);
        c.Line(steps[k], d, color, kDashed, 1.0);
      }
      c.Line(steps[k], total[k], color, kSolid, 2.5);
      char text[128];
      std::snprintf(text, sizeof text, "%s, %.2f m", plans[k].planner.c_str(), m.base_total);
      legend.push_back({text, color, kSolid, 2.5, ""});
    }
    legend.push_back({"each base", kGrey, kDashed, 1.0, ""});
    c.Legend(legend, true);
  });
}

std::vector<std::string> PlotTracking(const Scenario& s, const TrackingSeries& series,
                                      const std::string& stem) {
  constexpr double kDegrees = 180 / kPi;
  Range tr;
  tr.Add(series.t);
  if (!(tr.hi > tr.lo)) tr = {0, 1};
  // One panel per quantity, all from zero: [series][sample] with its limit.
  const auto from_zero = [](const std::vector<std::vector<double>>& v, double limit) {
    Range r;
    r.Add({0.0, limit});
    for (const std::vector<double>& x : v) r.Add(x);
    return Range{0, r.Padded(0.06).hi};
  };
  std::vector<std::vector<double>> tilt_deg;
  for (const std::vector<double>& v : series.tilt) {
    tilt_deg.emplace_back();
    for (double a : v) tilt_deg.back().push_back(a * kDegrees);
  }
  std::vector<std::vector<double>> lift_mm;
  for (const std::vector<double>& v : series.lift) {
    lift_mm.emplace_back();
    for (double h : v) lift_mm.back().push_back(std::max(0.0, h) * 1000);
  }
  const double tmax = s.robot.cables.tension_max;
  const Range er = from_zero({series.error}, series.max_error);
  const Range fr = from_zero(series.tension, tmax * (1 + series.tension_slack));
  const Range ar = from_zero(tilt_deg, series.tilt_threshold * kDegrees);
  const Range lr = from_zero(lift_mm, series.lift_threshold * 1000);
  // Base j and its cable j share a colour in every panel: one legend names them.
  const auto per_base = [&](Canvas& c, const std::vector<std::vector<double>>& v) {
    for (std::size_t j = 0; j < v.size(); ++j) {
      c.Line(series.t, v[j], SeriesColor(static_cast<int>(j)), kSolid, 1.4);
    }
  };
  return RenderFigure(stem, {1200, 1000}, [&](Canvas& c) {
    Panel(c, 0.72, 0.90, tr, er, "", "P error (m)",
          s.name + ": simulated run against the plan (MuJoCo)");
    WaypointTimes(c, s, er, true, tr);
    c.HLine(series.max_error, tr.lo, tr.hi, kRed, kDashed, 1.2);
    c.Line(series.t, series.error, kBlack, kSolid, 1.6);
    c.Legend({{"|p - p#dplan#u|", kBlack, kSolid, 1.6, ""},
              {"acceptance limit", kRed, kDashed, 1.2, ""}},
             true);

    Panel(c, 0.51, 0.69, tr, fr, "", "tension (N)", "");
    WaypointTimes(c, s, fr, false, tr);
    c.HLine(tmax, tr.lo, tr.hi, kRed, kDashed, 1.2);
    c.HLine(tmax * (1 + series.tension_slack), tr.lo, tr.hi, kRed, kDotted, 1.2);
    per_base(c, series.tension);
    std::vector<LegendEntry> legend;
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      legend.push_back({s.robot.bases[j].name + ", cable " + std::to_string(j + 1), SeriesColor(j),
                        kSolid, 1.4, ""});
    }
    legend.push_back({"max, +5 %", kRed, kDashed, 1.2, ""});
    c.Legend(legend, true);

    Panel(c, 0.30, 0.48, tr, ar, "", "tilt (deg)", "");
    WaypointTimes(c, s, ar, false, tr);
    c.HLine(series.tilt_threshold * kDegrees, tr.lo, tr.hi, kRed, kDashed, 1.2);
    per_base(c, tilt_deg);
    c.Legend({{"tipped above", kRed, kDashed, 1.2, ""}}, true);

    Panel(c, 0.09, 0.27, tr, lr, "t (s)", "lift (mm)", "");
    WaypointTimes(c, s, lr, false, tr);
    c.HLine(series.lift_threshold * 1000, tr.lo, tr.hi, kRed, kDashed, 1.2);
    per_base(c, lift_mm);
    c.Legend({{"lifted off above", kRed, kDashed, 1.2, ""}}, true);
  });
}

std::vector<std::string> PlotWorkspace(const Scenario& s, const WorkspaceGrid& g,
                                       const std::string& stem) {
  const int nx = static_cast<int>(g.xs.size()), ny = static_cast<int>(g.ys.size());
  Range mr;
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < ny; ++k) mr.Add(g.margin(i, k));
  }
  if (!(mr.hi >= mr.lo)) mr = {-1, 1};
  if (mr.hi - mr.lo < 1e-9) mr = {mr.lo - 0.5, mr.hi + 0.5};
  // -inf (an empty AWS), or anything not finite, is drawn at the bottom of the scale.
  std::vector<std::vector<double>> rows(nx, std::vector<double>(ny));
  std::vector<const double*> row_pointers(nx);
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < ny; ++k) {
      rows[i][k] = std::isfinite(g.margin(i, k)) ? g.margin(i, k) : mr.lo;
    }
    row_pointers[i] = rows[i].data();
  }
  const double hx = nx > 1 ? (g.xs[1] - g.xs[0]) / 2 : 0.01;
  const double hy = ny > 1 ? (g.ys[1] - g.ys[0]) / 2 : 0.01;
  const Range xr{g.xs[0] - hx, g.xs[nx - 1] + hx}, yr{g.ys[0] - hy, g.ys[ny - 1] + hy};
  // Colour map 1: negative mu in reds (darkest at the lowest), positive in viridis.
  const double zero = std::clamp((0 - mr.lo) / (mr.hi - mr.lo), 0.0, 1.0);
  std::vector<PLFLT> pos, r, gr, b;
  const auto point = [&](double at, int cr, int cg, int cb) {
    pos.push_back(at);
    r.push_back(cr / 255.0);
    gr.push_back(cg / 255.0);
    b.push_back(cb / 255.0);
  };
  if (zero > 0) {
    point(0, 103, 0, 13);
    point(std::max(0.0, zero - 1e-6), 252, 174, 145);
  }
  if (zero < 1) {
    const int viridis[5][3] = {
        {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    for (int k = 0; k < 5; ++k) {
      point(zero + (1 - zero) * k / 4.0, viridis[k][0], viridis[k][1], viridis[k][2]);
    }
  }
  if (pos.size() < 2) point(1, 253, 231, 37);
  pos.front() = 0;
  pos.back() = 1;
  return RenderFigure(stem, {}, [&](Canvas& c) {
    plstream& pl = c.pl();
    char title[160];
    std::snprintf(title, sizeof title, "%s: wrench-feasible workspace at z = %.3f m",
                  s.name.c_str(), g.z);
    TopView(c, xr, yr, title);
    pl.scmap1n(256);
    pl.scmap1l(true, static_cast<PLINT>(pos.size()), pos.data(), r.data(), gr.data(), b.data(),
               nullptr);
    pl.imagefr(row_pointers.data(), nx, ny, xr.lo, xr.hi, yr.lo, yr.hi, mr.lo, mr.hi, mr.lo, mr.hi,
               nullptr, nullptr);
    if (mr.lo < 0 && mr.hi > 0 && nx > 1 && ny > 1) {
      PLcGrid grid;
      std::vector<double> xs(g.xs.data(), g.xs.data() + nx), ys(g.ys.data(), g.ys.data() + ny);
      grid.xg = xs.data();
      grid.yg = ys.data();
      grid.nx = nx;
      grid.ny = ny;
      const double level = 0;
      pl.col0(kBlack);
      pl.lsty(kSolid);
      pl.width(2.0);
      pl.cont(row_pointers.data(), nx, ny, 1, nx, 1, ny, &level, 1, plcallback::tr1, &grid);
      pl.width(1.0);
    }
    DrawFurniture(c, s.environment, LargestInflation(s), false);
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      const double bx = g.bases[Config::Base(j, 0)], by = g.bases[Config::Base(j, 1)];
      c.Markers({bx}, {by}, kWhite, kDisc, 1.1);
      c.Markers({bx}, {by}, kBlack, kCircle, 1.1);
      pl.col0(kBlack);
      pl.schr(0, 0.9);
      pl.ptex(bx, by + 0.035 * (yr.hi - yr.lo), 1, 0, 0.5, s.robot.bases[j].name.c_str());
      pl.schr(0, 1.0);
    }
    Frame(pl);  // over the image's edges
    PLFLT width = 0, height = 0;
    PLINT label_opts[] = {PL_COLORBAR_LABEL_RIGHT};
    const char* labels[] = {"#gm (N); black line: #gm = 0"};
    const char* axis_opts[] = {"bcvtm"};
    PLFLT ticks[] = {0.0};
    PLINT sub_ticks[] = {0};
    PLINT n_values[] = {2};
    PLFLT range[] = {mr.lo, mr.hi};
    const PLFLT* values[] = {range};
    pl.schr(0, 0.8);
    pl.colorbar(&width, &height, PL_COLORBAR_IMAGE | PL_COLORBAR_LABEL_RIGHT,
                PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.02, 0.0, 0.04,
                0.9, kWhite, kBlack, kSolid, 0, 0, 0, 0, 1, label_opts, labels, 1, axis_opts, ticks,
                sub_ticks, n_values, values);
    pl.schr(0, 1.0);
  });
}

}  // namespace mcdpr::plot
