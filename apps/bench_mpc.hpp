#pragma once
// `autodrive bench mpc`: closed-loop MPC runs, solve-time statistics per horizon.

#include <string>

namespace autodrive::apps {

struct BenchMpcOptions {
  std::string source_dir{"."};  ///< where maps/ and config/ are
  bool json{false};
  double dlc_speed_kph{40.0};
  /// If set: a second MPC with this config (its horizon set to each N) solves
  /// every problem of the same closed loop, interleaved with the first (side
  /// by side, same machine state); its times and iterations are reported too.
  std::string compare_config;
  std::string backend;          ///< the QP solver of the first MPC ("": its config's)
  std::string compare_backend;  ///< the second MPC's solver (with the first's config unless compare_config)
  double mpc_time_cap_s{0.0};   ///< > 0: the wall-clock cap per solve of both MPCs (tests under sanitizers)
  std::string export_dir;       ///< if set: write MPC problems (N = 20, 30, 40) as JSON for the CasADi cross-check
};

int run_bench_mpc(const BenchMpcOptions& opt);

}  // namespace autodrive::apps
