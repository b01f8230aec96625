// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/input_file.h"

#include <filesystem>
#include <fstream>
#include <string>

#include "mcdpr/io/scenario_loader.h"

namespace mcdpr::io {

std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  if (path.empty()) throw ScenarioError("an empty path given for the " + what + " file");
  // The system would read the path up to its first NUL: a different file than the one named.
  if (const std::size_t nul = path.find('\0'); nul != std::string::npos) {
    throw ScenarioError(path.substr(0, nul) + "\\0" + path.substr(nul + 1) +
                        ": the path holds a NUL character at position " + std::to_string(nul + 1));
  }
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) {
    throw ScenarioError(path + ": is a directory, not a " + what + " file");
  }
  if (!std::filesystem::exists(status)) throw ScenarioError(path + ": cannot read: no such file");
  if (!std::filesystem::is_regular_file(status)) {
    throw ScenarioError(path + ": is not a regular file (a " + what + " file is expected)");
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw ScenarioError(path + ": file is " + std::to_string(size) + " bytes, above the limit of " +
                        std::to_string(max_bytes) + " for a " + what + " file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot read: permission denied or unreadable");
  // At most one buffer past the limit is read, so a file that grew after the size check cannot
  // make the read unbounded.
  std::string text;
  char buffer[1 << 16];
  while (text.size() <= max_bytes && in.read(buffer, sizeof buffer).gcount() > 0)
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  if (text.size() > max_bytes) {
    throw ScenarioError(path + ": above the limit of " + std::to_string(max_bytes) +
                        " bytes for a " + what + " file");
  }
  return text;
}

}  // namespace mcdpr::io
