#pragma once
// can-utils' log format, one frame per line: "(1702468800.123456) can0 101#0CFEE20406FF7500".

#include <optional>
#include <string>

#include "autodrive/hil/dbc.hpp"

namespace autodrive::hil {

struct LoggedFrame {
  double t_s{0.0};
  std::string iface;
  CanFrame frame;
};

std::string candump_line(double t_s, const std::string& iface, const CanFrame& f);
/// Parses one line; throws autodrive::Error naming `where` for a malformed one.
LoggedFrame parse_candump_line(const std::string& line, const std::string& where);

}  // namespace autodrive::hil
