#pragma once
// Whole-string number conversions for the parsers (private to the library):
// nothing on bad text instead of std::sto*'s exceptions, so each parser
// reports its own autodrive::Error with file, line and field.

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <optional>
#include <string>

namespace autodrive::util {

/// The whole of `s` as a double (may be inf or nan if `s` says so, or if it overflows: ERANGE).
inline std::optional<double> to_double(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE) return std::nullopt;
  return d;
}

/// The whole of `s` as a non-negative integer in `base` (no sign, no overflow).
inline std::optional<unsigned long> to_unsigned(const std::string& s, int base = 10) {
  // strtoul would skip blanks and accept a sign: neither is a non-negative integer.
  if (s.empty() || !std::isxdigit(static_cast<unsigned char>(s[0]))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const unsigned long v = std::strtoul(s.c_str(), &end, base);
  if (end != s.c_str() + s.size() || errno == ERANGE) return std::nullopt;
  return v;
}

}  // namespace autodrive::util
