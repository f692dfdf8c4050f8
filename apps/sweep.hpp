#pragma once
// `autodrive sweep`: many scenario runs in parallel processes, one run folder
// each, and a merged table of their KPIs (sweep.csv). A sweep's folder is
// resumable and shared by its shards: DIR/sweep.json lists its runs, each
// finished run leaves DIR/NAME.done.json (exit code, shard, host), and a run
// without one is (re)done by the next invocation; the table is made from the
// folder when every run is done (or by `autodrive sweep merge DIR`).

#include <string>
#include <vector>

namespace autodrive::apps {

struct SweepOptions {
  std::string sweep_file;
  std::string out_dir;
  int jobs{0};         ///< 0: one per core (under --slurm: 1 per array task)
  int shard_index{1};  ///< --shard K/N: this machine runs runs i with i % N == K - 1
  int shard_count{1};
  double mpc_time_cap_s{0.0};  ///< > 0: passed to every run
  std::string mpc_backend;     ///< "ipopt" or "qpoases": the MPC's QP solver (empty: the config's)
  std::string self;            ///< path of this executable (argv[0])
};

/// Submission of a sweep as one Slurm array job (one task per shard).
struct SlurmOptions {
  int shards{0};                         ///< array tasks (0: one per run)
  int max_parallel{0};                   ///< > 0: --array=1-N%K
  std::string partition;                 ///< empty: the cluster's default
  std::vector<std::string> sbatch_args;  ///< passed to sbatch as they are
  bool wait{false};                      ///< wait for the job, then merge and report
};

/// Runs this shard's runs that are not done yet; merges when the sweep is complete.
int run_sweep(const SweepOptions& opt);
/// `autodrive sweep merge DIR`: DIR/sweep.csv from the manifest and the run records.
int merge_sweep(const std::string& out_dir);
/// `autodrive sweep SWEEP --out DIR --slurm`: writes DIR/slurm/sweep.sbatch and submits it.
int submit_sweep_slurm(const SweepOptions& opt, const SlurmOptions& slurm);

namespace detail {
/// Writes DIR/sweep.json for the sweep (or checks that the one there lists the
/// same runs with the same options); returns the number of runs.
std::size_t prepare_sweep_folder(const SweepOptions& opt);
struct MergeResult {
  std::size_t total{0}, done{0}, failed{0};
};
/// DIR/sweep.csv (written atomically) from DIR/sweep.json and the records.
MergeResult write_sweep_table(const std::string& out_dir);
}  // namespace detail

}  // namespace autodrive::apps
