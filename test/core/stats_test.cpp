#include "autodrive/core/stats.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace autodrive {
namespace {

// The definition the runner's summaries, the benchmarks and the ROS
// diagnostics report by: linear between the closest ranks.
TEST(Stats, PercentilesInterpolateBetweenTheClosestRanks) {
  const std::vector<double> v = {4.0, 1.0, 3.0, 2.0};  // unsorted on purpose
  EXPECT_DOUBLE_EQ(median(v), 2.5);                    // the mean of the middle two
  EXPECT_DOUBLE_EQ(percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 100.0), 4.0);
  EXPECT_DOUBLE_EQ(percentile(v, 25.0), 1.75);  // numpy.percentile([1, 2, 3, 4], 25)
  EXPECT_DOUBLE_EQ(percentile({5.0, 1.0, 3.0}, 50.0), 3.0);
  EXPECT_DOUBLE_EQ(percentile(v, 250.0), 4.0);  // clamped to 0..100
  EXPECT_DOUBLE_EQ(percentile({}, 50.0), 0.0);
  EXPECT_TRUE(std::isnan(median({}, NAN)));
  EXPECT_DOUBLE_EQ(percentile({7.0}, 99.0), 7.0);
}

}  // namespace
}  // namespace autodrive
