// SPDX-License-Identifier: BSD-3-Clause
// The figures of a plan: paths, velocities, capacity margin, and the comparison of planners.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "canvas.h"
#include "figure_parts.h"
#include "mcdpr/model/configuration.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/plotting/figures.h"

namespace mcdpr::plot {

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

}  // namespace mcdpr::plot
