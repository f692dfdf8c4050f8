#pragma once
// `autodrive demo`: the vehicle models on a scripted test drive.

#include <string>

namespace autodrive::apps {

struct DemoOptions {
  std::string vehicle_file;
  std::string out_dir;
  std::string model{"four_wheel"};  ///< four_wheel | dynamic_bicycle | kinematic
  double dt_s{0.002};
};

/// Runs the demo; returns the process exit code. Throws autodrive::Error on
/// bad input.
int run_demo(const DemoOptions& opt);

}  // namespace autodrive::apps
