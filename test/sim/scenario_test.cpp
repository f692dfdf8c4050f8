#include "autodrive/sim/scenario.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::sim {
namespace {

const std::string kScenarios = std::string(AUTODRIVE_SOURCE_DIR) + "/config/scenarios";

std::string write_scenario(const std::string& name, const std::string& body) {
  // Beside the shipped ones, so that their relative paths resolve.
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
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
  EXPECT_EQ(a.controller, ControllerType::kPid);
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
}

}  // namespace
}  // namespace autodrive::sim
