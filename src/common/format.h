// SPDX-License-Identifier: BSD-3-Clause
// Internal: numbers in messages, with as many significant digits as the message needs.
#pragma once

#include <sstream>
#include <string>

namespace mcdpr::detail {

inline std::string FormatNumber(double v, int significant_digits = 6) {
  std::ostringstream s;
  s.precision(significant_digits);
  s << v;
  return s.str();
}

}  // namespace mcdpr::detail
