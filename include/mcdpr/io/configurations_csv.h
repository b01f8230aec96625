// SPDX-License-Identifier: BSD-3-Clause
// Reads configuration lists: CSV rows `px,py,pz,b1x,b1y,...,bpx,bpy` (F0, m), an optional header.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace mcdpr::io {

// At most this many rows (evaluate reports every configuration, traction over headings included).
inline constexpr std::size_t kMaxConfigurations = 10'000;
inline constexpr std::size_t kMaxConfigurationBytes = 16u << 20;

// A first line with no number in it is a header; every other line is a row of numbers. Throws
// ScenarioError (`FILE:LINE: column C: ...`) on a row with the wrong column count, a field that is
// not a finite number, more than kMaxConfigurations rows, or a file that is a directory.
std::vector<Eigen::VectorXd> ReadConfigurationsCsv(const std::string& path, int num_bases);

}  // namespace mcdpr::io
