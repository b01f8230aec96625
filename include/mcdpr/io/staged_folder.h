// SPDX-License-Identifier: BSD-3-Clause
// A run's output folder written whole or not at all. The files go into a hidden folder beside the
// output folder and are moved into it only at the end, so that a run that fails half-way (a full
// disk, an unwritable file) or is stopped leaves the output folder as it was.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace mcdpr::io {

// Makes a staging folder beside `dir` (and the folders above `dir` that do not exist yet) and
// calls write(staging folder), which writes the run's files and sub-folders there and returns
// false when the run was stopped. Then, unless stopped, removes `earlier` (an earlier run's files
// and folders, named relative to dir; missing ones are fine) from dir and moves everything staged
// into dir: one rename when dir does not exist, else one rename per file, on the same file system
// (no copy: a full disk cannot stop it). Stopped or failing, it removes the staging folder and
// the folders it made. A file error while writing or moving (io::FileError or std::filesystem's)
// comes out as an io::FileError naming the file in dir, never the staging folder. Returns false
// when stopped.
bool WriteWhole(const std::string& dir, const std::vector<std::string>& earlier,
                const std::function<bool(const std::string& staging)>& write);

}  // namespace mcdpr::io
