// SPDX-License-Identifier: BSD-3-Clause
// A PLplot page bound to one output file, with mcdpr's palette and the few drawing helpers the
// figures share (legends, dashed lines, markers). Internal to mcdpr::plot: only it sees PLplot.
#pragma once

#include <plstream.h>

#include <functional>
#include <string>
#include <vector>

namespace mcdpr::plot {

// Colour map 0 indices. Base j is drawn in BaseColor(j).
enum Color : int {
  kWhite = 0,
  kBlack = 1,
  kGrey = 2,
  kLightGrey = 3,
  kFurniture = 4,  // tables and obstacles, filled
  kRed = 5,
  kFirstSeries = 6,
};
inline constexpr int kNumSeriesColors = 10;
int SeriesColor(int k);

// PLplot line styles: 1 solid, 2 short dashes (reads as dotted), 3 long dashes.
inline constexpr int kSolid = 1, kDotted = 2, kDashed = 3;

// The plotting area of every figure ends at kPlotRight (normalized page x); the legends and the
// colour bar sit to its right.
inline constexpr double kPlotLeft = 0.11, kPlotRight = 0.72;

// Page size of every figure, pixels (PNG) and the same extent in the SVG.
struct PageSize {
  int width = 1200;
  int height = 800;
};

struct LegendEntry {
  std::string text;
  int color = kBlack;
  int line_style = kSolid;  // 0: no line
  double line_width = 1.5;
  std::string symbol;  // marker glyph (below), empty: none
};

class Canvas {
 public:
  // device: "pngcairo" or "svgcairo"; the page is written to `path` when the Canvas ends.
  Canvas(const std::string& device, const std::string& path, PageSize size);
  plstream& pl() { return pls_; }

  // Solid, dashed or dotted polyline of colour `color`, width in PLplot units.
  void Line(const std::vector<double>& x, const std::vector<double>& y, int color,
            int style = kSolid, double width = 1.5);
  // Horizontal line across the current window at y.
  void HLine(double y, double x0, double x1, int color, int style, double width = 1.0);
  void VLine(double x, double y0, double y1, int color, int style, double width = 1.0);
  // A marker glyph (below) centred at each point, scaled by `scale`.
  void Markers(const std::vector<double>& x, const std::vector<double>& y, int color,
               const std::string& symbol, double scale = 1.0);
  // Legend outside the viewport on its right, or inside at its top right.
  void Legend(const std::vector<LegendEntry>& entries, bool outside_right,
              double text_scale = 0.75);

 private:
  plstream pls_;
};

// Marker glyphs (UTF-8, drawn from the page's font by the cairo devices).
inline const std::string kCircle = "\u25CB";
inline const std::string kDisc = "\u25CF";
inline const std::string kSquare = "\u25A0";
inline const std::string kDiamond = "\u25C6";
inline const std::string kTriangle = "\u25B2";

// Draws the figure twice, as stem.png and stem.svg, each written to a temporary name beside it
// and renamed (no partial figure). Returns the two paths. Throws std::runtime_error naming the
// file when it cannot be written.
std::vector<std::string> RenderFigure(const std::string& stem, PageSize size,
                                      const std::function<void(Canvas&)>& draw);

}  // namespace mcdpr::plot
