// Semantic checks of a scenario (value ranges, geometry, task consistency). The loader reports
// syntax and types; this catches what is well-formed but wrong, for scenarios built in code too.
#pragma once

#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"

namespace mcdpr {

// One problem: the dotted key path it is about (e.g. "robot.bases[2].footprint") and what is wrong.
struct ValidationIssue {
  std::string path;
  std::string message;
};

// Limits that keep a scenario inside what the tool can handle on a 24 GiB machine.
inline constexpr int kMaxSteps = 5000;
inline constexpr int kMaxBases = 64;

// All issues found, in key order; empty when the scenario is valid.
std::vector<ValidationIssue> ValidateScenario(const Scenario& scenario);

}  // namespace mcdpr
