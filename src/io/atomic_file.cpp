// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "mcdpr/io/file_error.h"

namespace mcdpr::io {

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const std::filesystem::path target(path);
  const std::string temp = (target.parent_path() / ("." + target.filename().string() + ".tmp-" +
                                                    std::to_string(::getpid())))
                               .string();
  FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) throw FileError(path + ": cannot write: " + std::strerror(errno));
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!written || !flushed || !closed || std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    throw FileError(path + ": cannot write: " + reason);
  }
}

void RemoveEarlierRun(const std::string& dir, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const std::filesystem::path file = std::filesystem::path(dir) / name;
    std::error_code ec;
    std::filesystem::remove(file, ec);
    if (ec)
      throw FileError(file.string() + ": cannot remove an earlier run's file: " + ec.message());
  }
}

}  // namespace mcdpr::io
