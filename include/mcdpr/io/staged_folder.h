// SPDX-License-Identifier: BSD-3-Clause
// A run's output folder written whole or not at all. The files go into a hidden folder beside the
// output folder and are moved into it only at Commit, so that a run that fails half-way (a full
// disk, an unwritable file) or is stopped leaves the output folder as it was.
#pragma once

#include <exception>
#include <string>
#include <vector>

namespace mcdpr::io {

class StagedFolder {
 public:
  // Makes the staging folder beside `dir` (and the folders above `dir` that do not exist yet,
  // which an uncommitted run removes again). Throws io::FileError naming `dir` when it cannot.
  explicit StagedFolder(std::string dir);
  // Not committed: removes the staging folder with everything in it, and the folders it made.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where the run writes its files (and sub-folders).
  const std::string& path() const { return staging_; }

  // Calls write() and returns what it returns; a file error it throws (io::FileError or
  // std::filesystem's) comes out as an io::FileError that names the file in dir, not in the
  // staging folder, which the user never sees.
  template <class Write>
  auto Writing(Write&& write) const {
    try {
      return write();
    } catch (const std::exception& e) {
      RethrowAsFileError(e);
    }
  }

  // Removes `earlier` (an earlier run's files and folders, named relative to dir; missing ones
  // are fine) from dir, then moves everything staged into dir: one rename when dir does not exist,
  // else one rename per file, on the same file system (no copy: a full disk cannot stop it).
  // Throws io::FileError naming the file that cannot be moved or removed.
  void Commit(const std::vector<std::string>& earlier);

 private:
  // Rethrows `e` as an io::FileError with the staging folder's name replaced by dir's when it is
  // a file error, else as it is.
  [[noreturn]] void RethrowAsFileError(const std::exception& e) const;

  std::string dir_;
  std::string staging_;
  std::vector<std::string> made_;  // the folders above dir this object created, deepest first
  bool committed_ = false;
};

}  // namespace mcdpr::io
