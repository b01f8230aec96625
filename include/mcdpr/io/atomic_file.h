// Output files appear whole or not at all: written to a temporary name in the same folder, then
// renamed over the target (rename is atomic within one file system).
#pragma once

#include <string>

namespace mcdpr::io {

// Throws std::runtime_error naming the file when it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace mcdpr::io
