#pragma once
// `autodrive bench mpc`: closed-loop MPC runs, solve-time statistics per horizon.

#include <string>

namespace autodrive::apps {

struct BenchMpcOptions {
  std::string source_dir{"."};  ///< where maps/ and config/ are
  bool json{false};
  double dlc_speed_kph{40.0};
  /// >= 0: a second MPC with this MUMPS ordering solves every problem of the
  /// same closed loop (side by side, same machine state), its times reported too.
  int compare_pivot_order{-1};
  std::string export_dir;  ///< if set: write MPC problems (N = 20, 30, 40) as JSON for the CasADi cross-check
};

int run_bench_mpc(const BenchMpcOptions& opt);

}  // namespace autodrive::apps
