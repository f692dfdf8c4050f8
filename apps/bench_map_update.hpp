#pragma once
// `autodrive bench map-update`: what an obstacle appearing on the lot costs the
// stack: the distance field rebuilt whole vs updated around the changed
// cells, one collision checker and one planner.

#include <string>

namespace autodrive::apps {

struct BenchMapUpdateOptions {
  std::string source_dir{"."};
  int updates{60};  ///< boxes placed and removed (each counts twice)
  bool json{false};
};

int run_bench_map_update(const BenchMapUpdateOptions& opt);

}  // namespace autodrive::apps
