// SPDX-License-Identifier: BSD-3-Clause
// Output files appear whole or not at all: written to a temporary name in the same folder, then
// renamed over the target (rename is atomic within one file system).
#pragma once

#include <string>
#include <vector>

#include "mcdpr/io/file_error.h"

namespace mcdpr::io {

// Throws io::FileError naming the file when it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content);

// Removes the files of an earlier run from dir before a new run writes there, so that its files
// are never mixed with the new ones (missing files are fine). Throws io::FileError naming
// the file when one cannot be removed.
void RemoveEarlierRun(const std::string& dir, const std::vector<std::string>& names);

}  // namespace mcdpr::io
