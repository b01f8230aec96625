// SPDX-License-Identifier: BSD-3-Clause
// A file that cannot be read or written (a missing folder, no permission, a full disk): the
// command names the file and exits as for bad input, unlike a bug.
#pragma once

#include <stdexcept>

namespace mcdpr::io {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A read stopped because the caller's keep_going said so (a Ctrl-C): not bad input.
class Stopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mcdpr::io
