#include "autodrive/collision/obstacle_layer.hpp"

#include <gtest/gtest.h>

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/core/error.hpp"

namespace autodrive::collision {
namespace {
map::OccupancyGrid empty_lot() {
  return map::OccupancyGrid(60, 40, 0.5, {0.0, 0.0});
}

// A lidar-like scan of a short wall at x = 15 m, y in [8, 12], from (5, 10).
std::vector<Point2> wall_scan() {
  std::vector<Point2> hits;
  for (double y = 8.0; y <= 12.0; y += 0.1) hits.push_back({15.0, y});
  return hits;
}
}  // namespace

TEST(ObstacleLayer, ScanMarksHitsAndProjectsChangedCells) {
  const map::OccupancyGrid base = empty_lot();
  ObstacleLayer layer(base);
  layer.insert_scan({5.0, 10.0}, wall_scan(), 0.0);
  map::OccupancyGrid combined;
  const auto changed = layer.project(base, &combined);
  EXPECT_EQ(changed.size(), 9u);  // cells y 8.0 .. 12.0 at 0.5 m in the x = 15 column
  for (const auto& c : changed) {
    EXPECT_EQ(c.x, 30);
    EXPECT_TRUE(combined.is_obstacle(c.x, c.y));
  }
  EXPECT_TRUE(layer.project(base, &combined).empty());  // nothing new
}

// The van stopped 0.05 m short of a wall's face at x = 15.15 m: its body's
// front at x = 15.1 lies inside the face's cells (x in [15, 15.5)). Projected with
// the body as known free space, those cells stay free, so that a plan can
// start from where the van stands; the rest of the wall is kept, and so is a
// static obstacle under the body (the map's own cells are not the layer's).
TEST(ObstacleLayer, TheBodyWhereTheVanStandsIsNeverCoveredByPerceivedCells) {
  map::OccupancyGrid base = empty_lot();
  base.set(27, 20, map::OccupancyGrid::kOccupied);  // a static cell under the body (x 13.5-14)
  ObstacleLayer layer(base);
  std::vector<Point2> face;
  for (double y = 6.0; y <= 14.0; y += 0.1) face.push_back({15.15, y});
  layer.insert_scan({10.0, 10.0}, face, 0.0);
  const map::Polygon into = map::Polygon::rectangle({13.1, 10.0, 0.0}, 4.0, 2.0);  // front at x = 15.1
  map::OccupancyGrid plain, cleared;
  ObstacleLayer other(base);
  other.insert_scan({10.0, 10.0}, face, 0.0);
  other.project(base, &plain);
  layer.project(base, &cleared, &into);
  EXPECT_TRUE(plain.is_obstacle(30, 20));     // y 10-10.5: in front of the body, covered by it
  EXPECT_FALSE(cleared.is_obstacle(30, 20));  // kept free: the body is there
  EXPECT_FALSE(cleared.is_obstacle(30, 18));  // y 9-9.5: also under the body
  EXPECT_TRUE(cleared.is_obstacle(30, 14));   // y 7-7.5: beside the body, still the wall
  EXPECT_TRUE(cleared.is_obstacle(27, 20));   // the static map's cell is not the layer's to clear
}

TEST(ObstacleLayer, RaysClearCellsThatAreNoLongerThere) {
  const map::OccupancyGrid base = empty_lot();
  ObstacleLayer layer(base);
  layer.insert_scan({5.0, 10.0}, {{10.0, 10.0}}, 0.0);  // an obstacle at 10 m
  map::OccupancyGrid combined;
  layer.project(base, &combined);
  EXPECT_TRUE(combined.is_obstacle(20, 20));
  // It moved away: later beams pass through its cell to a wall behind.
  for (int i = 0; i < 5; ++i) layer.insert_scan({5.0, 10.0}, {{20.0, 10.0}}, 1.0 + i);
  const auto changed = layer.project(base, &combined);
  EXPECT_FALSE(combined.is_obstacle(20, 20));
  EXPECT_TRUE(combined.is_obstacle(40, 20));
  EXPECT_EQ(changed.size(), 2u);
}

TEST(ObstacleLayer, TheUnseenBackOfAnObstacleCountsUntilARaySeesIt) {
  const map::OccupancyGrid base = empty_lot();
  ObstacleLayerOptions o;
  o.occluded_depth_m = 1.0;
  ObstacleLayer layer(base, o);
  layer.insert_scan({5.0, 10.25}, {{10.1, 10.25}}, 0.0);  // the front face of something at x = 10
  map::OccupancyGrid combined;
  layer.project(base, &combined);
  EXPECT_TRUE(combined.is_obstacle(20, 20));   // the hit, x in [10, 10.5)
  EXPECT_TRUE(combined.is_obstacle(21, 20));   // hidden behind it, up to 1 m
  EXPECT_TRUE(combined.is_obstacle(22, 20));   // 10.1 + 1.0 = 11.1 lies in [11, 11.5)
  EXPECT_FALSE(combined.is_obstacle(23, 20));  // beyond the assumed depth
  EXPECT_FALSE(combined.is_obstacle(19, 20));  // in front: the ray saw it free
  // Seen from the side (rays along y through the hidden cells to a wall at
  // y = 15): the hidden cells clear, the hit stays.
  for (int i = 0; i < 5; ++i) {
    layer.insert_scan({10.75, 5.0}, {{10.75, 15.0}}, 1.0 + i);
    layer.insert_scan({11.25, 5.0}, {{11.25, 15.0}}, 1.0 + i);
  }
  layer.project(base, &combined);
  EXPECT_TRUE(combined.is_obstacle(20, 20));
  EXPECT_FALSE(combined.is_obstacle(21, 20));
  EXPECT_FALSE(combined.is_obstacle(22, 20));
  // Without the option only the hit cell counts (the default).
  ObstacleLayer plain(base);
  plain.insert_scan({5.0, 10.25}, {{10.1, 10.25}}, 0.0);
  plain.project(base, &combined);
  EXPECT_TRUE(combined.is_obstacle(20, 20));
  EXPECT_FALSE(combined.is_obstacle(21, 20));
  o.occluded_depth_m = -1.0;
  EXPECT_THROW(ObstacleLayer(base, o), Error);
}

TEST(ObstacleLayer, OldObstaclesDecay) {
  const map::OccupancyGrid base = empty_lot();
  ObstacleLayerOptions o;
  o.decay_time_s = 2.0;
  ObstacleLayer layer(base, o);
  layer.insert_scan({5.0, 10.0}, wall_scan(), 0.0);
  layer.decay(1.0);
  EXPECT_EQ(layer.occupied_cells(), 9u);
  layer.decay(2.5);
  EXPECT_EQ(layer.occupied_cells(), 0u);
}

TEST(ObstacleLayer, BadPointsAreSkippedAndCounted) {
  const map::OccupancyGrid base = empty_lot();
  ObstacleLayer layer(base);
  layer.insert_scan({5.0, 10.0}, {{std::nan(""), 1.0}, {1e9, 1.0}, {12.0, 10.0}}, 0.0);
  EXPECT_EQ(layer.skipped_points(), 2u);
  EXPECT_EQ(layer.occupied_cells(), 1u);
}

TEST(ObstacleLayer, FeedsTheCollisionChecker) {
  // The re-planning loop: sensors see an obstacle, the grid is updated, the
  // checker answers accordingly.
  const map::OccupancyGrid base = empty_lot();
  FclCollisionChecker checker(Footprint{4.569, 1.844, 1.048, 0.0}, base, {});
  const Pose2 in_front_of_wall{12.0, 10.0, 0.0};  // nose at 15.5 m
  EXPECT_FALSE(checker.in_collision(in_front_of_wall));
  ObstacleLayer layer(base);
  layer.insert_scan({5.0, 10.0}, wall_scan(), 0.0);
  map::OccupancyGrid combined;
  const auto changed = layer.project(base, &combined);
  checker.update_grid(combined, changed);
  EXPECT_TRUE(checker.in_collision(in_front_of_wall));
  EXPECT_FALSE(checker.in_collision({8.0, 10.0, 0.0}));
  EXPECT_NEAR(checker.clearance_m({8.0, 10.0, 0.0}), 15.0 - 11.521, 1e-3);
}

}  // namespace autodrive::collision
