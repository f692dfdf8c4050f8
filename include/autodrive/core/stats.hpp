#pragma once
// Order statistics of measured figures (solve and step times, planning times):
// one definition for the runner, the benchmarks and the ROS diagnostics.

#include <algorithm>
#include <cmath>
#include <vector>

namespace autodrive {

/// The p-th percentile (p in 0..100) of `v`, linear between the closest
/// ranks (numpy's default: the median of an even count is the mean of the
/// middle two, p = 100 the maximum); `empty` when `v` has no values.
inline double percentile(std::vector<double> v, double p, double empty = 0.0) {
  if (v.empty()) return empty;
  std::sort(v.begin(), v.end());
  const double idx = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(idx)), hi = static_cast<std::size_t>(std::ceil(idx));
  return v[lo] + (idx - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

inline double median(std::vector<double> v, double empty = 0.0) {
  return percentile(std::move(v), 50.0, empty);
}

}  // namespace autodrive
