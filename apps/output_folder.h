// SPDX-License-Identifier: BSD-3-Clause
// The output folder is checked before any work, so that a folder that cannot be written is
// refused at once (exit 2) rather than after the planning run.
#pragma once

#include <string>

namespace mcdpr::cli {

// Throws UsageError naming `flag` unless `dir` is a writable folder or can be created as one: not
// empty, not a file or under one, in a folder where a file can be created (checked by creating
// and removing one, which also catches read-only and pseudo file systems such as /proc).
void CheckOutputFolder(const std::string& dir, const std::string& flag);

}  // namespace mcdpr::cli
