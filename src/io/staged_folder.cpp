// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/staged_folder.h"

#include <cerrno>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <system_error>

#include "mcdpr/io/file_error.h"

namespace mcdpr::io {
namespace fs = std::filesystem;
namespace {

// Moves every entry of `from` into `to` (an existing folder); a folder that exists on both sides
// is merged entry by entry.
void MoveInto(const fs::path& from, const fs::path& to) {
  for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
    const fs::path target = to / entry.path().filename();
    std::error_code ec;
    if (entry.is_directory() && fs::is_directory(fs::symlink_status(target))) {
      MoveInto(entry.path(), target);
      continue;
    }
    fs::rename(entry.path(), target, ec);
    if (ec) throw FileError(target.string() + ": cannot write: " + ec.message());
  }
}

// The staging folder of one run (WriteWhole).
class StagedFolder {
 public:
  explicit StagedFolder(std::string dir);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::string& path() const { return staging_; }
  // `e` as an io::FileError with the staging folder's name replaced by dir's when it is a file
  // error, else `e` itself (called from its handler).
  [[noreturn]] void RethrowAsFileError(const std::exception& e) const;
  void Commit(const std::vector<std::string>& earlier);

 private:
  std::string dir_;
  std::string staging_;
  std::vector<std::string> made_;  // the folders above dir this object created, deepest first
  bool committed_ = false;
};

StagedFolder::StagedFolder(std::string dir) : dir_(std::move(dir)) {
  const fs::path target = fs::absolute(dir_);
  fs::path parent = target.parent_path();
  std::error_code ec;
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    made_.push_back(p.string());
    if (p == p.parent_path()) break;
  }
  fs::create_directories(parent, ec);
  if (!ec) {
    // A short name, so that a long folder name still leaves room for it (NAME_MAX); mkdtemp
    // makes it unique among processes and threads.
    std::string name = (parent / ".mcdpr-staging-XXXXXX").string();
    if (::mkdtemp(name.data()) != nullptr) {
      staging_ = name;
    } else {
      ec = std::error_code(errno, std::generic_category());
    }
  }
  if (ec) {
    const std::string reason = ec.message();
    for (const std::string& m : made_) fs::remove(m, ec);
    throw FileError(dir_ + ": cannot make the output folder: " + reason);
  }
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) {
    fs::remove_all(staging_, ec);
    for (const std::string& m : made_) fs::remove(m, ec);  // each only if empty
  }
}

void StagedFolder::RethrowAsFileError(const std::exception& e) const {
  const bool file_error = dynamic_cast<const FileError*>(&e) != nullptr ||
                          dynamic_cast<const fs::filesystem_error*>(&e) != nullptr;
  if (!file_error) throw;
  std::string message = e.what();
  for (std::size_t at; (at = message.find(staging_)) != std::string::npos;) {
    message.replace(at, staging_.size(), dir_);
  }
  throw FileError(message);
}

void StagedFolder::Commit(const std::vector<std::string>& earlier) {
  std::error_code ec;
  const fs::path dir(dir_);
  if (!fs::exists(fs::symlink_status(dir, ec))) {
    fs::rename(staging_, dir, ec);
    if (ec) throw FileError(dir_ + ": cannot write: " + ec.message());
    committed_ = true;
    return;
  }
  for (const std::string& name : earlier) {
    const fs::path file = dir / name;
    fs::remove_all(file, ec);
    if (ec)
      throw FileError(file.string() + ": cannot remove an earlier run's file: " + ec.message());
  }
  MoveInto(staging_, dir);
  fs::remove_all(staging_, ec);
  committed_ = true;
}

}  // namespace

bool WriteWhole(const std::string& dir, const std::vector<std::string>& earlier,
                const std::function<bool(const std::string& staging)>& write) {
  StagedFolder staged(dir);
  try {
    if (!write(staged.path())) return false;
  } catch (const std::exception& e) {
    staged.RethrowAsFileError(e);
  }
  staged.Commit(earlier);
  return true;
}

}  // namespace mcdpr::io
