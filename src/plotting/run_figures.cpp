// SPDX-License-Identifier: BSD-3-Clause
// The figures of a simulated run (tracking) and of a workspace map.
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
