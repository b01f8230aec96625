// SPDX-License-Identifier: BSD-3-Clause
// The replay's scripts, compiled in from their files (cmake/EmbedText.cmake): three.js and its
// OrbitControls from Debian's libjs-three, and src/io/replay/viewer.js.
#pragma once

#include <string>

namespace mcdpr::io::replay {

std::string ThreeJs();
std::string OrbitControlsJs();
std::string ViewerJs();

}  // namespace mcdpr::io::replay
