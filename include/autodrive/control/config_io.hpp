#pragma once
// YAML files for the controllers (config/mpc_setting1.yaml, config/pid.yaml).
// Every field is optional (defaults of MpcConfig / PidConfig); unknown
// fields, wrong types and invalid values throw autodrive::Error naming the
// file, the field and the line.

#include <optional>
#include <string>

#include "autodrive/control/mpc.hpp"
#include "autodrive/control/pid.hpp"

namespace autodrive::control {

MpcConfig load_mpc_config(const std::string& path);
PidConfig load_pid_config(const std::string& path);
/// "ipopt" or "qpoases" (a command-line option, `where`); "": none. Throws
/// autodrive::Error for another name, or qpoases in a build without it.
std::optional<QpBackend> parse_qp_backend(const std::string& name, const std::string& where);

}  // namespace autodrive::control
