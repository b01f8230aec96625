// SPDX-License-Identifier: BSD-3-Clause
#include "canvas.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include "mcdpr/io/file_error.h"

namespace mcdpr::plot {
namespace {

struct Rgb {
  int r, g, b;
};

// White page, black ink, greys, furniture, red, then a ten-colour qualitative series
// (the "tab10" palette: distinct in colour and in lightness for most colour-blind readers).
constexpr std::array<Rgb, kFirstSeries + kNumSeriesColors> kPalette = {{
    {255, 255, 255},
    {0, 0, 0},
    {110, 110, 110},
    {200, 200, 200},
    {214, 196, 160},
    {200, 30, 30},
    {31, 119, 180},
    {255, 127, 14},
    {44, 160, 44},
    {214, 39, 40},
    {148, 103, 189},
    {140, 86, 75},
    {227, 119, 194},
    {127, 127, 127},
    {188, 189, 34},
    {23, 190, 207},
}};

// cairo numbers its surfaces per process (<g id="surface1569">): the same figure drawn twice
// would differ by that unreferenced id. It is made constant.
void MakeSvgDeterministic(const std::string& path) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string key = "id=\"surface";
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return;
  const std::size_t end = text.find('"', at + key.size());
  if (end == std::string::npos) return;
  text.replace(at, end - at, key + "1");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw io::FileError(path + ": cannot write the figure");
}

}  // namespace

int SeriesColor(int k) { return kFirstSeries + (k % kNumSeriesColors); }

Canvas::Canvas(const std::string& device, const std::string& path, PageSize size) {
  pls_.sdev(device.c_str());
  pls_.sfnam(path.c_str());
  pls_.spage(0, 0, size.width, size.height, 0, 0);
  std::array<PLINT, kPalette.size()> r{}, g{}, b{};
  for (std::size_t k = 0; k < kPalette.size(); ++k) {
    r[k] = kPalette[k].r;
    g[k] = kPalette[k].g;
    b[k] = kPalette[k].b;
  }
  pls_.scmap0(r.data(), g.data(), b.data(), static_cast<PLINT>(kPalette.size()));
  pls_.init();
  pls_.adv(0);
  pls_.col0(kBlack);
  pls_.schr(0, 1.0);
}

void Canvas::Line(const std::vector<double>& x, const std::vector<double>& y, int color, int style,
                  double width) {
  if (x.size() < 2 || x.size() != y.size()) return;
  pls_.col0(color);
  pls_.lsty(style);
  pls_.width(width);
  pls_.line(static_cast<PLINT>(x.size()), x.data(), y.data());
  pls_.lsty(kSolid);
  pls_.width(1.0);
}

void Canvas::HLine(double y, double x0, double x1, int color, int style, double width) {
  Line({x0, x1}, {y, y}, color, style, width);
}

void Canvas::VLine(double x, double y0, double y1, int color, int style, double width) {
  Line({x, x}, {y0, y1}, color, style, width);
}

void Canvas::Markers(const std::vector<double>& x, const std::vector<double>& y, int color,
                     const std::string& symbol, double scale) {
  if (x.empty() || x.size() != y.size()) return;
  pls_.col0(color);
  pls_.schr(0, scale);
  pls_.string(static_cast<PLINT>(x.size()), x.data(), y.data(), symbol.c_str());
  pls_.schr(0, 1.0);
}

void Canvas::Legend(const std::vector<LegendEntry>& entries, bool outside_right,
                    double text_scale) {
  const int n = static_cast<int>(entries.size());
  if (n == 0) return;
  std::vector<PLINT> opts(n), text_colors(n), line_colors(n), line_styles(n), symbol_colors(n),
      symbol_numbers(n), box_colors(n, 0), box_patterns(n, 0);
  std::vector<PLFLT> line_widths(n), symbol_scales(n), box_scales(n, 0), box_widths(n, 0);
  std::vector<const char*> texts(n), symbols(n);
  for (int k = 0; k < n; ++k) {
    const LegendEntry& e = entries[k];
    opts[k] = (e.line_style > 0 ? PL_LEGEND_LINE : 0) | (e.symbol.empty() ? 0 : PL_LEGEND_SYMBOL);
    if (opts[k] == 0) opts[k] = PL_LEGEND_NONE;
    text_colors[k] = kBlack;
    line_colors[k] = e.color;
    line_styles[k] = e.line_style > 0 ? e.line_style : kSolid;
    line_widths[k] = e.line_width;
    symbol_colors[k] = e.color;
    symbol_scales[k] = 0.7;
    symbol_numbers[k] = e.line_style > 0 ? 2 : 1;
    texts[k] = e.text.c_str();
    symbols[k] = e.symbol.empty() ? "" : e.symbol.c_str();
  }
  PLFLT width = 0, height = 0;
  // Outside: at the top of the page's right margin, beside the plotting area;
  // inside: the viewport's top right corner.
  const PLINT position =
      outside_right
          ? (PL_POSITION_LEFT | PL_POSITION_TOP | PL_POSITION_INSIDE | PL_POSITION_SUBPAGE)
          : (PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_INSIDE | PL_POSITION_VIEWPORT);
  PLFLT vx0 = 0, vx1 = 0, vy0 = 0, vy1 = 0;
  pls_.gvpd(vx0, vx1, vy0, vy1);
  pls_.legend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position,
              outside_right ? kPlotRight + 0.012 : 0.01, outside_right ? 1 - vy1 : 0.01, 0.035,
              kWhite, kBlack, kSolid, 0, 0, n, opts.data(), 0.6, text_scale, 1.7, 0.0,
              text_colors.data(), texts.data(), box_colors.data(), box_patterns.data(),
              box_scales.data(), box_widths.data(), line_colors.data(), line_styles.data(),
              line_widths.data(), symbol_colors.data(), symbol_scales.data(), symbol_numbers.data(),
              symbols.data());
}

std::vector<std::string> RenderFigure(const std::string& stem, PageSize size,
                                      const std::function<void(Canvas&)>& draw) {
  std::vector<std::string> written;
  for (const auto& [device, extension] :
       {std::pair<std::string, std::string>{"pngcairo", ".png"}, {"svgcairo", ".svg"}}) {
    const std::string path = stem + extension;
    const std::string temporary = path + ".partial";
    {
      // PLplot exits the process when it cannot open its file: find out first.
      std::ofstream probe(temporary, std::ios::binary | std::ios::trunc);
      if (!probe) throw io::FileError(path + ": cannot write the figure");
    }
    std::error_code ec;
    try {
      {
        Canvas canvas(device, temporary, size);
        draw(canvas);
      }  // the page is flushed and the file closed when the stream ends
      if (extension == ".svg") MakeSvgDeterministic(temporary);
    } catch (...) {
      std::filesystem::remove(temporary, ec);
      throw;
    }
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
      std::filesystem::remove(temporary, ec);
      throw io::FileError(path + ": cannot write the figure: " + ec.message());
    }
    written.push_back(path);
  }
  return written;
}

}  // namespace mcdpr::plot
