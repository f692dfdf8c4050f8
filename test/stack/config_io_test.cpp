#include "autodrive/stack/config_io.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/sim/scenario.hpp"

namespace autodrive::stack {
namespace {

const std::string kConfig = std::string(AUTODRIVE_SOURCE_DIR) + "/config";

// A file in the temporary folder whose names of shipped files ("evan.yaml",
// "../maps/...") are made absolute paths into config/; removed after the test.
struct TempFile {
  std::string path;
  TempFile(const std::string& name, std::string text)
      : path((std::filesystem::temp_directory_path() / ("autodrive_" + name)).string()) {
    for (const std::string shipped : {"evan.yaml", "mpc_setting1.yaml", "stack.yaml", "no_such_van.yaml", "../maps/"}) {
      for (std::size_t at = text.find(shipped); at != std::string::npos;
           at = text.find(shipped, at + kConfig.size() + 1 + shipped.size())) {
        if (at > 0 && text[at - 1] == '/') break;  // made absolute already
        text.insert(at, kConfig + "/");
      }
    }
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StackConfigIo, TheShippedStackFileIsTheStackOfTheObstacleScenarios) {
  const StackConfig c = load_stack_config(kConfig + "/stack.yaml");
  EXPECT_EQ(c.controller, ControllerType::kMpc);
  EXPECT_DOUBLE_EQ(c.speed.max_speed_mps, 2.0);
  EXPECT_DOUBLE_EQ(c.safety.stop_margin_m, 3.0);
  EXPECT_DOUBLE_EQ(c.planner.wheelbase_m, c.vehicle.geometry.wheelbase_m);
  EXPECT_NEAR(c.parked.yaw_rad, 3.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(std::filesystem::path(c.can_dbc).filename(), "evan.dbc");
  EXPECT_DOUBLE_EQ(c.mpc.solver.deadline_s, 0.040);
  // A test's raised cap waits for every solve.
  const StackConfig capped =
      load_stack_config(kConfig + "/stack.yaml", ControllerOverrides{2.0, std::nullopt, std::nullopt});
  EXPECT_DOUBLE_EQ(capped.mpc.solver.max_cpu_time_s, 2.0);
  EXPECT_DOUBLE_EQ(capped.mpc.solver.deadline_s, 0.0);
  // The scenarios that point to it get the same stack as from their own sections.
  const sim::Scenario sc = sim::load_scenario(kConfig + "/scenarios/obstacle_replan.yaml");
  EXPECT_EQ(sc.stack_file, kConfig + "/scenarios/../stack.yaml");
  const StackConfig from_scenario = sim::stack_config(sc);
  EXPECT_DOUBLE_EQ(from_scenario.safety.stop_margin_m, c.safety.stop_margin_m);
  EXPECT_EQ(from_scenario.mpc.horizon, c.mpc.horizon);
  EXPECT_DOUBLE_EQ(from_scenario.control_dt_s, c.control_dt_s);
}

TEST(StackConfigIo, ABadStackFileIsRefusedWithTheFileTheFieldAndTheLine) {
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {"vehicle: evan.yaml\ncontroller: {type: mpc, config: mpc_setting1.yaml}\nsafety: {stop_margin: 3}\n",
       "safety.stop_margin"},
      {"vehicle: evan.yaml\ncontroller: {type: lqr, config: mpc_setting1.yaml}\n", "expected mpc, pid or pure_pursuit"},
      {"vehicle: evan.yaml\ncontroller: {type: mpc}\n", "controller.config: missing field"},
      {"controller: {type: mpc, config: mpc_setting1.yaml}\n", "vehicle: missing field"},
      {"vehicle: evan.yaml\ncontroller: {type: mpc, config: mpc_setting1.yaml}\nsupervisor: {retry_s: -1}\n",
       "supervisor.retry_s"},
      {"vehicle: evan.yaml\ncontroller: {type: mpc, config: mpc_setting1.yaml}\nspeed: {max_speed_mps: .nan}\n",
       "speed.max_speed_mps"},
      {"vehicle: no_such_van.yaml\ncontroller: {type: mpc, config: mpc_setting1.yaml}\n", "no_such_van.yaml"},
      {"vehicle: evan.yaml\ncontroller: {type: mpc, config: mpc_setting1.yaml\n", "YAML syntax error"},
  };
  for (const Case& c : cases) {
    const TempFile f("test_stack_bad.yaml", c.text);
    const std::string what = error_of([&] { (void)load_stack_config(f.path); });
    EXPECT_NE(what.find(c.expect), std::string::npos) << c.text << " -> " << what;
    EXPECT_NE(what.find("test_stack_bad.yaml"), std::string::npos) << what;
  }
}

TEST(StackConfigIo, AScenarioWithAStackFileMayNotGiveTheStacksSectionsToo) {
  const std::string head = "map: ../maps/parking_lot.lot.yaml\nstack: stack.yaml\ntarget: {space: B05}\n";
  for (const std::string& extra :
       {std::string("speed: {max_speed_mps: 1.0}\n"), std::string("vehicle: evan.yaml\n"),
        std::string("sim: {control_dt_s: 0.05}\n"), std::string("sensors: {gps: {position_gain: 0.5}}\n")}) {
    const TempFile f("test_scenario_with_stack.yaml", head + extra);
    const std::string what = error_of([&] { (void)sim::load_scenario(f.path); });
    EXPECT_NE(what.find("given by the stack file"), std::string::npos) << extra << " -> " << what;
  }
  const TempFile ok("test_scenario_with_stack.yaml", head + "sim: {seed: 3}\n");
  EXPECT_EQ(sim::load_scenario(ok.path).seed, 3u);
}

}  // namespace
}  // namespace autodrive::stack
