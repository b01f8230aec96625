// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: any bytes as a scenario file. Loading either succeeds with a scenario that
// passes validation, or throws ScenarioError; anything else (a crash, another exception, a
// sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/validation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mcdpr::Scenario s = mcdpr::io::LoadScenarioText(text, "fuzz.yaml");
    if (!mcdpr::ValidateScenario(s).empty()) __builtin_trap();  // loaded means valid
  } catch (const mcdpr::io::ScenarioError&) {
  }
  return 0;
}
