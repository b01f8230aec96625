// SPDX-License-Identifier: BSD-3-Clause
// The one way mcdpr reports what is wrong with an input: a list of issues, each naming where
// (a key path, an option) and what. Empty means valid.
#pragma once

#include <string>
#include <vector>

namespace mcdpr {

struct ValidationIssue {
  std::string path;     // "robot.bases[2].mass", "period_s", ...
  std::string message;  // "must be > 0 (got -1)"
};
using ValidationIssues = std::vector<ValidationIssue>;

// "path: message", the first issue's (empty for none): what a refusal shows.
inline std::string FirstIssue(const ValidationIssues& issues) {
  return issues.empty() ? std::string() : issues.front().path + ": " + issues.front().message;
}

}  // namespace mcdpr
