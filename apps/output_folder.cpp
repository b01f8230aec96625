// SPDX-License-Identifier: BSD-3-Clause
#include "output_folder.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "commands.h"

namespace mcdpr::cli {

void CheckOutputFolder(const std::string& dir, const std::string& flag) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw UsageError(flag + ": the output folder is empty");
  // The folder itself, or the nearest folder above it that exists (the rest is created later).
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec);
  if (ec || existing.string().size() >= PATH_MAX) {
    throw UsageError(
        flag + ": the path is " + std::to_string(std::max(existing.string().size(), dir.size())) +
        " characters long, more than the system takes (PATH_MAX " + std::to_string(PATH_MAX) + ")");
  }
  for (const fs::path& part : existing) {
    if (part.string().size() > NAME_MAX) {
      throw UsageError(flag + ": the name " + part.string().substr(0, 40) + "... is " +
                       std::to_string(part.string().size()) +
                       " characters long, more than the system takes (NAME_MAX " +
                       std::to_string(NAME_MAX) + ")");
    }
  }
  while (!fs::exists(existing, ec)) {
    if (fs::is_symlink(fs::symlink_status(existing, ec))) {
      throw UsageError(flag + " " + dir + ": " + existing.string() + " is a symbolic link to " +
                       fs::read_symlink(existing, ec).string() + ", which does not exist");
    }
    if (!existing.has_parent_path() || existing.parent_path() == existing) break;
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) {
    throw UsageError(flag + " " + dir + ": " + existing.string() +
                     (existing == fs::absolute(dir)
                          ? " is a file, not a folder"
                          : " is a file: no folder can be made under it"));
  }
  const fs::path probe = existing / (".mcdpr-write-check-" + std::to_string(::getpid()));
  FILE* f = std::fopen(probe.c_str(), "wb");
  const int error = errno;
  if (f == nullptr) {
    throw UsageError(flag + " " + dir + ": cannot write in " + existing.string() + ": " +
                     std::strerror(error));
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

}  // namespace mcdpr::cli
