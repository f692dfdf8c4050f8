#pragma once
// A CAN frame's data bytes as one run of hex digits ("0CFE" = 0x0C 0xFE), as
// candump logs and socketcand frames write them (private to the hil module).

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>

#include "autodrive/hil/dbc.hpp"

namespace autodrive::hil::detail {

/// `hex` (an even run of at most 16 hex digits; empty: no data) into f.dlc and
/// f.data; false, f untouched, for anything else.
inline bool parse_hex_payload(const std::string& hex, CanFrame& f) {
  if (hex.size() % 2 != 0 || hex.size() > 16 ||
      !std::all_of(hex.begin(), hex.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); })) {
    return false;
  }
  const auto nibble = [](char c) {
    return static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : std::tolower(c) - 'a' + 10);
  };
  f.data.fill(0);
  f.dlc = static_cast<std::uint8_t>(hex.size() / 2);
  for (std::size_t i = 0; i < f.dlc; ++i) {
    f.data[i] = static_cast<std::uint8_t>(nibble(hex[2 * i]) * 16 + nibble(hex[2 * i + 1]));
  }
  return true;
}

/// f's data bytes appended to `out` as upper-case hex digits, two a byte.
inline void append_hex_payload(std::string& out, const CanFrame& f) {
  char b[3];
  for (int i = 0; i < f.dlc; ++i) {
    std::snprintf(b, sizeof b, "%02X", f.data[static_cast<std::size_t>(i)]);
    out += b;
  }
}

}  // namespace autodrive::hil::detail
