#pragma once
// `autodrive soak`: hours of continuous driving in the lot, leg after leg
// (leave the space the van stands in, drive, park in the next), in one
// process: the resident memory after each leg and the control steps' compute.

#include <string>

namespace autodrive::apps {

struct SoakOptions {
  std::string scenario_file;  ///< a parking-lot scenario: vehicle, controller, obstacles, per-leg duration
  std::string out_dir;        ///< legs.csv, soak.json and one run folder per leg
  double hours{1.0};          ///< simulated time to drive
  double mpc_time_cap_s{0.0};
  std::string mpc_backend;  ///< "ipopt" or "qpoases": the MPC's QP solver (empty: the config's)
  int warmup_legs{3};       ///< resident memory is compared with its value after these
  bool json{false};
};

/// Exit code: 0 when no leg collided or failed with an error, 1 otherwise,
/// 130 when interrupted (the legs so far are reported).
int soak_command(const SoakOptions& opt);

}  // namespace autodrive::apps
