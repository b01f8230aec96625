// SPDX-License-Identifier: BSD-3-Clause
// Reading an input file whole, with the refusals every reader shares: a missing path, a directory,
// a file above the reader's size limit, an unreadable file. Each throws io::ScenarioError naming
// the path and what it was expected to hold.
#pragma once

#include <cstddef>
#include <string>

namespace mcdpr::io {

// The file's bytes; `what` names its kind in messages ("scenario", "plan", "configurations").
std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes);

}  // namespace mcdpr::io
