// SPDX-License-Identifier: BSD-3-Clause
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

// A number in [lo, hi] (after kFiniteNumber or kWholeNumber), told in the user's own terms:
// CLI11's Range prints its bounds with "%f", 300 digits for the largest double.
inline CLI::Validator InRange(double lo, double hi) {
  const auto text = [](double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  };
  const std::string bounds =
      std::isinf(hi) ? "must be >= " + text(lo) : "must be in " + text(lo) + " .. " + text(hi);
  return CLI::Validator(
      [lo, hi, bounds](std::string& value) -> std::string {
        const double v = std::strtod(value.c_str(), nullptr);
        if (v >= lo && v <= hi) return "";
        return bounds + ", got " + value;
      },
      "[" + text(lo) + " - " + text(hi) + "]", "range");
}
// A number > 0 (after kFiniteNumber).
inline const CLI::Validator kPositive(
    [](std::string& value) -> std::string {
      return std::strtod(value.c_str(), nullptr) > 0 ? "" : "must be > 0, got " + value;
    },
    "POSITIVE", "positive");
inline const CLI::Validator kNonNegative = InRange(0, HUGE_VAL);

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
