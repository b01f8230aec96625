// SPDX-License-Identifier: BSD-3-Clause
// Reads `mcdpr-scenario/1` YAML files (examples/FORMAT.md) into the model types, with every error
// reported as `FILE:LINE:COLUMN: key.path: what is wrong`.
#pragma once

#include <stdexcept>
#include <string>

#include "mcdpr/model/scenario.h"

namespace mcdpr::io {

// Bad input: the message is the full `FILE:LINE:COLUMN: key.path: problem` text (one per line
// when several problems were found).
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads and validates a scenario file. Throws ScenarioError on any problem.
Scenario LoadScenarioFile(const std::string& path);

// A scenario file's text, with the loader's refusals (missing, a directory, above its size limit,
// unreadable); LoadScenarioText validates it.
std::string ReadScenarioFile(const std::string& path);

// Same, from text; `source` names it in messages.
Scenario LoadScenarioText(const std::string& text, const std::string& source);

}  // namespace mcdpr::io
