// SPDX-License-Identifier: BSD-3-Clause
// The bundled examples (examples/, equal to the shared scenarios) and what tests ask of plans.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/planning/plan.h"

namespace mcdpr::testing {

// examples/<file>, loaded as the CLI loads it.
inline Scenario LoadExample(const std::string& file) {
  return io::LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/" + file);
}

// Whether one of `violations` says exactly `message`.
inline bool Names(const std::vector<Violation>& violations, const std::string& message) {
  return std::any_of(violations.begin(), violations.end(),
                     [&](const Violation& v) { return v.message == message; });
}

}  // namespace mcdpr::testing
