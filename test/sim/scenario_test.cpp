#include "autodrive/sim/scenario.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"

namespace autodrive::sim {
namespace {

const std::string kScenarios = std::string(AUTODRIVE_SOURCE_DIR) + "/config/scenarios";

std::string write_scenario(const std::string& name, const std::string& body) {
  // In a folder of this process's own (ctest runs tests as parallel
  // processes), naming the shipped map, vehicle and controller files by
  // absolute path.
  const auto dir = std::filesystem::temp_directory_path() / ("autodrive_scenario_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << "map: " << kScenarios << "/../../maps/parking_lot.lot.yaml\n"
                      << "vehicle: " << kScenarios << "/../evan.yaml\n"
                      << "controller: {type: pid, config: " << kScenarios << "/../pid.yaml}\n"
                      << body;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    load_scenario(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ShippedScenariosLoad) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kScenarios)) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = load_scenario(e.path().string());
    EXPECT_FALSE(s.name.empty());
    // A lot or a route, and the file is there.
    EXPECT_NE(s.lot_file.empty(), s.route_file.empty()) << e.path();
    EXPECT_TRUE(std::filesystem::exists(s.lot_file.empty() ? s.route_file : s.lot_file)) << e.path();
    ++n;
  }
  EXPECT_GE(n, 3);
  const Scenario a = load_scenario(kScenarios + "/aisle_obstacle.yaml");
  ASSERT_EQ(a.obstacles.size(), 1u);
  ASSERT_TRUE(a.obstacles[0].trigger_point.has_value());
  EXPECT_EQ(a.checks.emergency_stops, 1);
  EXPECT_EQ(a.controller, ControllerType::kMpc);
  const Scenario d = load_scenario(kScenarios + "/dlc_mpc_60.yaml");
  EXPECT_NEAR(d.start_speed_mps, 60.0 / 3.6, 1e-3);
  EXPECT_FALSE(d.speed.stop_at_end);
}

TEST(Scenario, BadFieldsAreNamedWithTheirLine) {
  std::string m = error_of(write_scenario("s1.yaml", "target: {space: B05}\nduraton_s: 10\n"));
  EXPECT_NE(m.find("duraton_s (line 5): unknown field"), std::string::npos) << m;
  m = error_of(write_scenario("s2.yaml", "target: {space: B05}\nduration_s: -3\n"));
  EXPECT_NE(m.find("duration_s"), std::string::npos) << m;
  m = error_of(write_scenario("s3.yaml", "target: {space: B05, pose: {x: 1, y: 2, yaw: 0}}\n"));
  EXPECT_NE(m.find("target: give exactly one of space or pose"), std::string::npos) << m;
  m = error_of(write_scenario("s4.yaml", "target: {space: B05, direction: sideways}\n"));
  EXPECT_NE(m.find("target.direction"), std::string::npos) << m;
  m = error_of(write_scenario("s5.yaml", "target: {space: B05}\nobstacles:\n  - {pose: {x: 1, y: nan, yaw: 0}}\n"));
  EXPECT_NE(m.find("obstacles[0].pose"), std::string::npos) << m;
  m = error_of(write_scenario("s6.yaml", "target: {space: B05}\nsensors: {lidar: {beams: 0}}\n"));
  EXPECT_NE(m.find("sensors.lidar.beams"), std::string::npos) << m;
  m = error_of(write_scenario("s7.yaml", "target: {space: B05}\nsim: {plant_dt_s: 0.003}\n"));
  EXPECT_NE(m.find("whole multiple"), std::string::npos) << m;
  EXPECT_NE(error_of(write_scenario("s8.yaml", "duration_s: 5\n")).find("target: missing field"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/x.yaml").find("cannot open"), std::string::npos);
  // A route scenario: a lot as well, a target or obstacles are mistakes.
  const std::string route = "route: " + kScenarios + "/../../maps/route_loop.route.yaml\n";
  m = error_of(write_scenario("s9.yaml", route));
  EXPECT_NE(m.find("map: give exactly one of map (a lot) or route"), std::string::npos) << m;
  m = error_of(write_scenario("s10.yaml", "target: {space: B05}\nstart_speed_mps: -1\n"));
  EXPECT_NE(m.find("start_speed_mps"), std::string::npos) << m;
  // A blocked margin wider than the planning margin would stop the van on every path.
  m = error_of(
      write_scenario("s11.yaml", "target: {space: B05}\nsafety: {planning_margin_m: 0.2, blocked_margin_m: 0.3}\n"));
  EXPECT_NE(m.find("safety.blocked_margin_m"), std::string::npos) << m;
  m = error_of(write_scenario("s12.yaml", "target: {space: B05}\nrandomize: {start_xy_m: -1}\n"));
  EXPECT_NE(m.find("randomize.start_xy_m"), std::string::npos) << m;
  m = error_of(write_scenario("s13.yaml", "target: {space: B05}\nrandomize: {obstacle_speed: 1}\n"));
  EXPECT_NE(m.find("randomize.obstacle_speed (line 5): unknown field"), std::string::npos) << m;
  // The operator's alternatives: space ids, and only beside a target space.
  m = error_of(write_scenario("s14.yaml", "target: {space: B05, alternatives: C11}\n"));
  EXPECT_NE(m.find("target.alternatives (line 4): expected a list of space ids"), std::string::npos) << m;
  m = error_of(write_scenario("s15.yaml", "target: {pose: {x: 1, y: 2, yaw: 0}, alternatives: [C11]}\n"));
  EXPECT_NE(m.find("target.alternatives: spaces to pick instead of a target space: give target.space"),
            std::string::npos)
      << m;
}

TEST(Scenario, RandomisationIsDrawnFromTheSeedWithinItsAmplitudes) {
  Scenario sc = load_scenario(kScenarios + "/integral.yaml");
  ASSERT_TRUE(sc.randomize.any());
  ASSERT_EQ(sc.obstacles.size(), 1u);
  const Pose2 start0 = *sc.start;
  const ScriptedObstacle box0 = sc.obstacles[0];
  std::vector<double> xs;
  for (std::uint32_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    sc.seed = seed;
    Pose2 a = start0, b = start0;
    const Scenario ra = randomized(sc, &a), rb = randomized(sc, &b);
    EXPECT_EQ(a.x_m, b.x_m);  // the same seed, the same draw
    EXPECT_EQ(ra.obstacles[0].pose.x_m, rb.obstacles[0].pose.x_m);
    EXPECT_LE(std::abs(a.x_m - start0.x_m), sc.randomize.start_xy_m);
    EXPECT_LE(std::abs(a.y_m - start0.y_m), sc.randomize.start_xy_m);
    EXPECT_LE(std::abs(angle_diff(a.yaw_rad, start0.yaw_rad)), sc.randomize.start_yaw_rad);
    EXPECT_LE(std::abs(ra.obstacles[0].pose.x_m - box0.pose.x_m), sc.randomize.obstacle_xy_m);
    EXPECT_LE(std::abs(ra.obstacles[0].trigger_radius_m - box0.trigger_radius_m), sc.randomize.obstacle_trigger_m);
    xs.push_back(ra.obstacles[0].pose.x_m);
  }
  std::sort(xs.begin(), xs.end());
  EXPECT_GT(xs.back() - xs.front(), 0.2);  // the seeds do differ
  sc.randomize = Randomization{};          // none: unchanged
  Pose2 c = start0;
  EXPECT_EQ(randomized(sc, &c).obstacles[0].pose.x_m, box0.pose.x_m);
  EXPECT_EQ(c.x_m, start0.x_m);
}

}  // namespace
}  // namespace autodrive::sim
