// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/report_html.h"

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "mcdpr/io/file_error.h"
#ifdef MCDPR_WITH_REPLAY
#include "replay_assets.h"
#endif

namespace mcdpr::io {
namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path + ": cannot read the figure for report.html");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

constexpr const char* kStyle =
    R"(body{font-family:sans-serif;margin:2em auto;max-width:1240px;color:#222}
h1{font-size:1.5em}h2{font-size:1.15em;margin-top:1.6em}
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:0.25em 0.7em;text-align:left}
td.num{text-align:right;font-variant-numeric:tabular-nums}
.good{color:#17752d;font-weight:bold}.bad{color:#b01c1c;font-weight:bold}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{color:#555}
ul.notes li{color:#b01c1c}
.replay-view canvas{display:block;width:100%;border:1px solid #ddd}
.replay-controls{display:flex;gap:0.8em;align-items:center;margin:0.5em 0}
.replay-controls input[type=range]{flex:1}.replay-legend{color:#555;font-size:0.9em})";

// The replay: three.js, its orbit controls and the viewer, inlined after the scene they read.
void WriteReplay([[maybe_unused]] std::ostringstream& h,
                 [[maybe_unused]] const std::string& scene) {
#ifdef MCDPR_WITH_REPLAY
  h << "<h2>Replay</h2>\n<div id=\"mcdpr-replay\"></div>\n"
    << "<script type=\"application/json\" id=\"mcdpr-replay-scene\">" << scene << "</script>\n"
    << "<script>" << replay::ThreeJs() << "</script>\n<script>" << replay::OrbitControlsJs()
    << "</script>\n<script>" << replay::ViewerJs() << "</script>\n";
#endif
}

}  // namespace

bool ReplayAvailable() {
#ifdef MCDPR_WITH_REPLAY
  return true;
#else
  return false;
#endif
}

std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
    }
  }
  return out;
}

std::string ReportHtml(const Report& r) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << Escape(r.title)
    << "</title>\n<style>" << kStyle << "</style></head><body>\n";
  h << "<h1>" << Escape(r.title) << "</h1>\n";
  h << "<p>Status: <span class=\"" << (r.good ? "good" : "bad") << "\">" << Escape(r.status)
    << "</span></p>\n";
  if (!r.summary.empty()) {
    h << "<h2>Summary</h2>\n<table>\n";
    for (const auto& [label, value] : r.summary) {
      h << "<tr><th>" << Escape(label) << "</th><td class=\"num\">" << Escape(value)
        << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  if (!r.table.empty()) {
    h << "<table>\n";
    for (std::size_t i = 0; i < r.table.size(); ++i) {
      h << "<tr>";
      for (std::size_t k = 0; k < r.table[i].size(); ++k) {
        const bool header = i == 0 || k == 0;
        h << (header ? "<th>" : "<td class=\"num\">") << Escape(r.table[i][k])
          << (header ? "</th>" : "</td>");
      }
      h << "</tr>\n";
    }
    h << "</table>\n";
  }
  if (!r.notes.empty()) {
    h << "<h2>Notes</h2>\n<ul class=\"notes\">\n";
    for (const std::string& n : r.notes) h << "<li>" << Escape(n) << "</li>\n";
    h << "</ul>\n";
  }
  if (!r.links.empty()) {
    h << "<p>";
    for (std::size_t k = 0; k < r.links.size(); ++k) {
      h << (k ? " &middot; " : "") << "<a href=\"" << Escape(r.links[k].second) << "\">"
        << Escape(r.links[k].first) << "</a>";
    }
    h << "</p>\n";
  }
  if (!r.replay_scene.empty()) WriteReplay(h, r.replay_scene);
  if (!r.figures.empty()) h << "<h2>Figures</h2>\n";
  for (const ReportFigure& f : r.figures) {
    h << "<figure><img alt=\"" << Escape(f.caption) << "\" src=\"data:image/png;base64,"
      << Base64(ReadBytes(f.png_path)) << "\"><figcaption>" << Escape(f.caption);
    if (!f.svg_name.empty()) h << " (<a href=\"" << Escape(f.svg_name) << "\">SVG</a>)";
    h << "</figcaption></figure>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace mcdpr::io
