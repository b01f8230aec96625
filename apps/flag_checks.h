// Checks of numeric flags that CLI11's own validators miss: Range and PositiveNumber let NaN
// through (every comparison with NaN is false), and Range lets infinity through an open bound.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "commands.h"
#include "mcdpr/trajectory/motion_profile.h"

namespace mcdpr::cli {

// A finite number (put it before the range check of the same flag).
inline const CLI::Validator kFiniteNumber(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
      if (!std::isfinite(value)) return "must be a finite number, got '" + text + "'";
      return "";
    },
    "FINITE", "finite");

// A whole number (put it before the range check of an integer flag: CLI11's Range reads "2.5" as
// a number in range, and the flag would then fail with a misleading "not in range").
inline const CLI::Validator kWholeNumber(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      std::strtoll(text.c_str(), &end, 10);
      if (end == text.c_str() || *end != '\0') return "must be a whole number, got '" + text + "'";
      return "";
    },
    "INT", "whole");

// Refuses a motion of `duration` s sampled at `rate` Hz above kMaxSamples samples, before any work
// (UsageError naming `source`, where the duration comes from, and --rate).
inline void CheckSampleCount(double duration, double rate, const std::string& source) {
  if (SampleCount(duration, rate) <= kMaxSamples) return;
  std::ostringstream what;
  what << source << " with --rate: " << duration << " s at " << rate << " Hz make ";
  throw UsageError(
      what.str() + std::to_string(static_cast<long long>(SampleCount(duration, rate))) +
      " samples, above the limit of " + std::to_string(static_cast<long long>(kMaxSamples)) +
      ": lower --rate or plan a shorter task");
}

}  // namespace mcdpr::cli
