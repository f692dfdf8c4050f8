#pragma once
// `autodrive bench planner`: hybrid A* on lot queries and every shipped TPCAP
// case, side by side with OMPL's RRT* on the same queries.

#include <string>
#include <vector>

namespace autodrive::apps {

struct BenchPlannerOptions {
  std::string source_dir{"."};
  bool json{false};
  std::vector<double> ompl_times_s{1.0, 5.0};  ///< {} or {0} skips RRT*
  int repeat{3};
  std::string only;
  std::string lot_config;    ///< planner config for the lot queries (default: built-in)
  std::string tpcap_config;  ///< planner config for the TPCAP cases (default: tpcap_defaults())
  /// Also plan every query with FCL's exact check (CollisionOptions::exact_through_fcl),
  /// interleaved with ours, and report the time ratio and whether the paths agree.
  bool compare_fcl{false};
  /// forbid, cost or allow instead of the lot's space_crossing; with zones,
  /// every lot query is also planned through the spaces, interleaved.
  std::string space_crossing;
};

int run_bench_planner(const BenchPlannerOptions& opt);

}  // namespace autodrive::apps
