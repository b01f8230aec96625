// SPDX-License-Identifier: BSD-3-Clause
// report.html: one self-contained page per output folder (no network: the PNG figures are
// embedded as data URIs, the SVG files beside the page are linked, three.js and the replay's
// viewer are inlined) with the run's summary and, where the build has it, the 3D replay.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mcdpr::io {

struct ReportFigure {
  std::string caption;
  std::string png_path;  // read and embedded
  std::string svg_name;  // linked, relative to the page (empty: no link)
};

struct Report {
  std::string title;   // e.g. the scenario's name and the command
  std::string status;  // "optimal", "feasible", "passed", ...
  bool good = true;    // the status in green (else red)
  std::vector<std::pair<std::string, std::string>> summary;  // label, value
  // An optional table (first row the header), e.g. the planners side by side.
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> notes;                          // violations, failed checks
  std::vector<std::pair<std::string, std::string>> links;  // text, relative href
  std::vector<ReportFigure> figures;
  // The 3D replay's scene (io/replay.h's ReplaySceneJson); empty: no replay.
  std::string replay_scene;
};

// False when mcdpr was built without three.js (Debian's libjs-three): the page has no replay.
bool ReplayAvailable();

// The page. Throws std::runtime_error naming the PNG that cannot be read.
std::string ReportHtml(const Report& report);

// RFC 4648 base64 of bytes (for data URIs).
std::string Base64(const std::string& bytes);

}  // namespace mcdpr::io
