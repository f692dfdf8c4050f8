#pragma once
// `autodrive sweep`: many scenario runs in parallel processes, one run folder
// each, and a merged table of their KPIs (sweep.csv).

#include <string>

namespace autodrive::apps {

struct SweepOptions {
  std::string sweep_file;
  std::string out_dir;
  int jobs{0};         ///< 0: one per core
  int shard_index{1};  ///< --shard K/N: this machine runs runs i with i % N == K - 1
  int shard_count{1};
  double mpc_time_cap_s{0.0};  ///< > 0: passed to every run
  std::string mpc_backend;     ///< "ipopt" or "qpoases": the MPC's QP solver (empty: the config's)
  std::string self;            ///< path of this executable (argv[0])
};

int run_sweep(const SweepOptions& opt);

}  // namespace autodrive::apps
