// SPDX-License-Identifier: BSD-3-Clause
// Checks of figure files: a PNG's signature and IHDR size, an SVG's root element, and a size
// above what an empty page compresses to.
#pragma once

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace mcdpr::test {

inline std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct PngInfo {
  bool valid = false;
  std::uint32_t width = 0, height = 0;
};

// The signature, then the IHDR chunk first (PNG spec 5.2, 11.2.2): big-endian width and height.
inline PngInfo ReadPngInfo(const std::string& bytes) {
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  PngInfo info;
  if (bytes.size() < 33 || bytes.compare(0, 8, kSignature) != 0) return info;
  if (bytes.compare(12, 4, "IHDR") != 0) return info;
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  info.width = be32(16);
  info.height = be32(20);
  // The file ends with the IEND chunk: a truncated file does not.
  info.valid = bytes.size() >= 12 && bytes.compare(bytes.size() - 8, 4, "IEND") == 0;
  return info;
}

inline bool LooksLikeSvg(const std::string& text) {
  return text.rfind("<?xml", 0) == 0 && text.find("<svg") != std::string::npos &&
         text.find("</svg>") != std::string::npos;
}

// A 1200 x 800 page with only a frame, ticks and labels takes about 20 kB as PNG and 43 kB as SVG
// (test_plotting checks that it stays below these); a figure with its curves is well above them.
inline constexpr std::size_t kMinFigurePngBytes = 30'000;
inline constexpr std::size_t kMinFigureSvgBytes = 100'000;

}  // namespace mcdpr::test
