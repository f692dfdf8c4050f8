#include "autodrive/hil/candump.hpp"

#include <cmath>
#include <cstdio>
#include <regex>

#include "autodrive/core/error.hpp"

#include "hex_payload.hpp"
#include "util/numbers.hpp"

namespace autodrive::hil {

std::string candump_line(double t_s, const std::string& iface, const CanFrame& f) {
  const long long usec_total = std::llround(t_s * 1e6);
  char buf[96];
  int n = std::snprintf(buf, sizeof buf, "(%lld.%06lld) %s %03X#", usec_total / 1000000, usec_total % 1000000,
                        iface.c_str(), static_cast<unsigned>(f.id));
  std::string out(buf, static_cast<std::size_t>(n));
  detail::append_hex_payload(out, f);
  return out;
}

LoggedFrame parse_candump_line(const std::string& line, const std::string& where) {
  static const std::regex re(R"(^\s*\((\d+)\.(\d{6})\)\s+(\S+)\s+([0-9A-Fa-f]{1,3})#([0-9A-Fa-f]*)\s*$)");
  std::smatch m;
  if (!std::regex_match(line, m, re)) throw Error(where, "not a candump line: '" + line + "'");
  LoggedFrame lf;
  const std::string hex = m[5];  // hex digits by the pattern
  if (!detail::parse_hex_payload(hex, lf.frame))
    throw Error(where, "payload of " + std::to_string(hex.size()) + " hex digits");
  const auto seconds = util::to_double(m[1].str()), micros = util::to_double(m[2].str());
  if (!seconds || !std::isfinite(*seconds)) throw Error(where, "timestamp out of range: '" + m[1].str() + "'");
  lf.t_s = *seconds + *micros * 1e-6;
  lf.iface = m[3];
  lf.frame.id = static_cast<std::uint32_t>(std::stoul(m[4], nullptr, 16));
  return lf;
}

}  // namespace autodrive::hil
