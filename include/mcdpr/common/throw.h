// SPDX-License-Identifier: BSD-3-Clause
// Preconditions on paths a user can reach, checked with the offending values in the message (as
// Drake's DRAKE_THROW_UNLESS): a wrong size or range says what it got, not only that it failed.
//
//   MCDPR_THROW_UNLESS(x.size() == Config::Size(p), x.size(), p);
// throws std::invalid_argument("Size: x.size() == Config::Size(p) failed (x.size() = 7, p = 4)").
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mcdpr::detail {

// "a, f(b, c), d" -> {"a", "f(b, c)", "d"}: the argument names as the macro spelled them.
inline std::string_view NextName(std::string_view& names) {
  int depth = 0;
  std::size_t k = 0;
  for (; k < names.size(); ++k) {
    const char c = names[k];
    if (c == '(' || c == '[' || c == '{' || c == '<') ++depth;
    if (c == ')' || c == ']' || c == '}' || c == '>') --depth;
    if (c == ',' && depth <= 0) break;
  }
  std::string_view name = names.substr(0, k);
  names = k < names.size() ? names.substr(k + 1) : std::string_view{};
  while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
  while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
  return name;
}

template <class... Values>
[[noreturn]] void ThrowUnless(const char* function, const char* condition, std::string_view names,
                              const Values&... values) {
  std::ostringstream out;
  out.precision(17);
  out << function << ": " << condition << " failed (";
  const char* separator = "";
  ((out << separator << NextName(names) << " = " << values, separator = ", "), ...);
  out << ")";
  throw std::invalid_argument(out.str());
}

}  // namespace mcdpr::detail

// Throws std::invalid_argument naming the function, the condition and each value given after it
// (at least one: the point is to show what was wrong).
#define MCDPR_THROW_UNLESS(condition, ...)                                           \
  do {                                                                               \
    if (!(condition)) {                                                              \
      ::mcdpr::detail::ThrowUnless(__func__, #condition, #__VA_ARGS__, __VA_ARGS__); \
    }                                                                                \
  } while (false)
