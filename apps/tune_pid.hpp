#pragma once
// `autodrive bench pid-tuning`: the grid search that chose config/pid.yaml.

#include <string>

namespace autodrive::apps {

/// Prints one row per (kp, zeta) and marks the best score; returns the exit code.
int run_pid_tuning(const std::string& source_dir);

}  // namespace autodrive::apps
