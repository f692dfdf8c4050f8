#include "autodrive/sim/world.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/sim/sensors.hpp"

namespace autodrive::sim {
namespace {

// 20 x 10 m at 0.5 m with a wall cell column at x = [15, 15.5).
map::OccupancyGrid walled() {
  map::OccupancyGrid g(40, 20, 0.5, {0.0, 0.0});
  for (int iy = 0; iy < 20; ++iy) g.set(30, iy, map::OccupancyGrid::kOccupied);
  return g;
}

TEST(World, RaysStopAtCellsBoxesAndTheMapEdge) {
  ScriptedObstacle box;
  box.id = "box";
  box.pose = {8.0, 5.0, 0.0};
  box.length_m = 2.0;
  box.width_m = 2.0;
  World w(walled(), {box});
  w.update(0.0, {0.0, 0.0});
  RayHit h = w.cast({2.0, 5.0}, 0.0, 30.0);  // east: the box's west face at x = 7
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range_m, 5.0, 1e-9);
  h = w.cast({2.0, 8.0}, 0.0, 30.0);  // above the box: the wall at x = 15
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range_m, 13.0, 1e-9);
  h = w.cast({2.0, 8.0}, 0.0, 5.0);  // out of range
  EXPECT_FALSE(h.hit);
  h = w.cast({2.0, 8.0}, M_PI / 2, 30.0);  // north: the map's edge at y = 10
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range_m, 2.0, 1e-9);
}

TEST(World, ObstaclesAppearByTimeOrByTriggerAndMove) {
  ScriptedObstacle timed;
  timed.id = "timed";
  timed.pose = {5.0, 5.0, 0.0};
  timed.appear_at_s = 2.0;
  timed.vx_mps = 1.0;
  timed.move_for_s = 1.0;
  ScriptedObstacle triggered;
  triggered.id = "triggered";
  triggered.pose = {12.0, 5.0, 0.0};
  triggered.trigger_point = Point2{10.0, 5.0};
  triggered.trigger_radius_m = 3.0;
  World w(walled(), {timed, triggered});
  EXPECT_TRUE(w.update(1.0, {0.0, 5.0}).empty());
  EXPECT_TRUE(w.active_obstacles().empty());
  EXPECT_EQ(w.update(2.0, {0.0, 5.0}), std::vector<std::string>{"timed"});
  EXPECT_EQ(w.update(6.0, {7.5, 5.0}), std::vector<std::string>{"triggered"});
  ASSERT_EQ(w.active_obstacles().size(), 2u);
  // Moved 1 m east in its 1 s of motion, then stopped.
  EXPECT_NEAR(w.active_obstacles()[0].bounds().min.x_m, 5.5, 1e-9);
  EXPECT_TRUE(w.update(7.0, {7.5, 5.0}).empty());  // fires once
}

TEST(World, CollisionAndClearanceOfAFootprint) {
  World w(walled(), {});
  const auto at = [](double x) { return map::Polygon::rectangle({x, 5.0, 0.0}, 4.0, 2.0); };
  EXPECT_FALSE(w.collides(at(12.0)));  // front face at x = 14
  EXPECT_NEAR(w.clearance_m(at(12.0)), 1.0, 1e-9);
  EXPECT_TRUE(w.collides(at(13.1)));  // 0.1 m into the wall
  EXPECT_TRUE(w.collides(at(1.9)));   // leaves the map
  ScriptedObstacle bad;
  bad.length_m = -1.0;
  EXPECT_THROW(World(walled(), {bad}), Error);
}

TEST(Sensors, GpsHasItsRateAndNoiseAndIsSeeded) {
  GpsConfig gps;
  gps.rate_hz = 5.0;
  gps.position_noise_m = 0.1;
  auto make = [&](std::uint32_t seed) { return Sensors(gps, {}, default_radar(3.5), default_lidar(), seed); };
  Sensors a = make(7), b = make(7), c = make(8);
  int fixes = 0;
  double sum2 = 0.0;
  Pose2 fa, fb, fc;
  bool differs = false;
  for (int k = 0; k < 10000; ++k) {
    const double t = 0.1 * k;  // polled at 10 Hz
    const bool got = a.gps(t, {1.0, 2.0, 0.0}, fa);
    ASSERT_EQ(got, b.gps(t, {1.0, 2.0, 0.0}, fb));
    c.gps(t, {1.0, 2.0, 0.0}, fc);
    if (!got) continue;
    ++fixes;
    EXPECT_EQ(fa.x_m, fb.x_m);  // same seed, same numbers
    differs = differs || fa.x_m != fc.x_m;
    sum2 += (fa.x_m - 1.0) * (fa.x_m - 1.0);
  }
  EXPECT_EQ(fixes, 5000);
  EXPECT_NEAR(std::sqrt(sum2 / fixes), 0.1, 0.005);
  EXPECT_TRUE(differs);
}

TEST(Sensors, LidarAndRadarSeeTheBoxAtItsRange) {
  ScriptedObstacle box;
  box.pose = {10.0, 5.0, 0.0};
  box.length_m = 1.0;
  box.width_m = 2.0;
  World w(walled(), {box});
  w.update(0.0, {});
  RangeSensorConfig radar = default_radar(3.5);
  radar.range_noise_m = 0.0;
  RangeSensorConfig lidar = default_lidar();
  lidar.range_noise_m = 0.0;
  Sensors s({}, {}, radar, lidar, 1);
  Scan scan;
  ASSERT_TRUE(s.radar(0.0, {2.0, 5.0, 0.0}, w, scan));  // bumper at x = 5.5, box face at 9.5
  ASSERT_FALSE(scan.hits.empty());
  for (const Point2& p : scan.hits) EXPECT_NEAR(p.x_m, 9.5, 1e-6);
  ASSERT_TRUE(s.lidar(0.0, {2.0, 5.0, 0.0}, w, scan));
  EXPECT_GT(scan.hits.size(), 300u);                      // walls, edge and box all around
  EXPECT_FALSE(s.lidar(0.05, {2.0, 5.0, 0.0}, w, scan));  // 10 Hz
}

}  // namespace
}  // namespace autodrive::sim
