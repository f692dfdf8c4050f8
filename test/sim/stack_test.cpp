#include "autodrive/sim/stack.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace autodrive::sim {
namespace {

// A 40 x 20 m lot with a parked car's side (a wall of cells) along y = 10.
struct Lot {
  map::OccupancyGrid grid{80, 40, 0.5, {0.0, 0.0}};
  collision::Footprint body = collision::Footprint::from_dimensions(3.0, 0.9, 1.0, 2.0);
  Lot() {
    for (int x = 30; x < 40; ++x) grid.set(x, 20, map::OccupancyGrid::kOccupied);  // x in [15, 20) m
  }
};

// A straight forward path along y = y0 from x = 2 to x = 35.
Path straight(double y0) {
  std::vector<Pose2> poses;
  for (int i = 0; i <= 330; ++i) poses.push_back({2.0 + 0.1 * i, y0, 0.0});
  return Path::from_poses(poses, std::vector<Direction>(poses.size(), Direction::kForward));
}

}  // namespace

TEST(Stack, APathPastAnObstacleIsSlowWhereTheBodyComesClose) {
  Lot lot;
  const collision::FclCollisionChecker checker(lot.body, lot.grid, {});
  SafetyConfig safety;  // 0.7 m/s at contact up to the cruise speed at 0.6 m
  // The car's cells span y in [10, 10.5); the body's left side is at y0 + 1.
  const Path close = straight(10.0 - 1.0 - 0.2);  // 0.2 m from the car
  const std::vector<double> caps = close_speed_caps(close, checker, safety, 2.0);
  ASSERT_EQ(caps.size(), close.size());
  const double beside = caps[static_cast<std::size_t>((17.0 - 2.0) / 0.1)];  // the car is beside the body
  // The clearance is read from the distance field: at most 0.2 m below the truth.
  EXPECT_LE(beside, 0.7 + (2.0 - 0.7) * 0.2 / 0.6 + 1e-9);
  EXPECT_GE(beside, 0.7 + (2.0 - 0.7) * 0.0 / 0.6);
  EXPECT_NEAR(checker.clearance_bound_m(close[150].pose), checker.clearance_m(close[150].pose), 0.2);
  EXPECT_DOUBLE_EQ(caps.front(), 2.0);  // far from the car
  EXPECT_DOUBLE_EQ(caps.back(), 2.0);
  // Far from everything: no caps at all; caps off: none either.
  EXPECT_TRUE(close_speed_caps(straight(4.0), checker, safety, 2.0).empty());
  safety.close_clearance_m = 0.0;
  EXPECT_TRUE(close_speed_caps(close, checker, safety, 2.0).empty());
}

}  // namespace autodrive::sim
