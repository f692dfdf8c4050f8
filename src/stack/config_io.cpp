#include "autodrive/stack/config_io.hpp"

#include <cmath>
#include <filesystem>

#include "autodrive/control/config_io.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/planning/config_io.hpp"
#include "autodrive/vehicle/params.hpp"

#include "stack/config_fields.hpp"
#include "util/yaml_fields.hpp"

namespace autodrive::stack {

StackFile parse_stack_file(const std::string& path) {
  const YAML::Node root = util::load_yaml_file(path, "stack file");
  StackFile f;
  f.file = path;
  try {
    auto beside = [&path](std::string& target) {
      return [&target, &path](const YAML::Node& n, const std::string& w) {
        target = util::resolve_beside(path, util::as_string(n, w));
      };
    };
    double yaw_deg = f.parked.yaw_rad * 180.0 / M_PI;
    const util::FieldTable controller = detail::controller_fields(f.controller, f.controller_file, path);
    const util::FieldTable speed = detail::speed_fields(f.speed);
    const util::FieldTable safety = detail::safety_fields(f.safety);
    const util::FieldTable parked = detail::parked_fields(f.parked, yaw_deg);
    const util::FieldTable supervisor = detail::supervisor_fields(f.supervisor);
    const util::FieldTable localizer = {{"position_gain", util::set_number(f.localizer.position_gain)},
                                        {"yaw_gain", util::set_number(f.localizer.yaw_gain)}};
    const util::FieldTable perception = {
        {"range_noise_m", util::set_number(f.range_noise_m)},
        {"lidar_mount", util::set_pose(f.lidar_mount)},
        {"radar_mount", [&f](const YAML::Node& n, const std::string& w) { f.radar_mount = util::as_pose(n, w); }}};
    const util::FieldTable can = {{"dbc", beside(f.can_dbc)}};
    const util::FieldTable top = {{"name", util::ignore_field()},
                                  {"description", util::ignore_field()},
                                  {"vehicle", beside(f.vehicle_file)},
                                  {"planner", beside(f.planner_file)},
                                  {"controller", util::nested(controller)},
                                  {"speed", util::nested(speed)},
                                  {"safety", util::nested(safety)},
                                  {"parked", util::nested(parked)},
                                  {"supervisor", util::nested(supervisor)},
                                  {"localizer", util::nested(localizer)},
                                  {"perception", util::nested(perception)},
                                  {"control_dt_s", util::set_number(f.control_dt_s)},
                                  {"can", util::nested(can)}};
    for (const char* k : {"vehicle", "controller"}) util::require_field(root, k, "");
    util::require_field(root["controller"], "config", "controller");
    util::apply_fields(root, "", top);
    f.parked.yaw_rad = yaw_deg * M_PI / 180.0;
  } catch (const Error& e) {
    throw e.within(path);
  }
  return f;
}

StackConfig resolve_stack_file(const StackFile& f, const ControllerOverrides& overrides) {
  StackConfig c;
  c.vehicle = vehicle::load_vehicle_params(f.vehicle_file);
  if (!f.planner_file.empty()) c.planner = planning::load_planner_config(f.planner_file);
  c.use_vehicle();
  c.controller = f.controller;
  if (f.controller == ControllerType::kMpc) {
    c.mpc = control::load_mpc_config(f.controller_file);
  } else {
    c.pid = control::load_pid_config(f.controller_file);
  }
  c.apply(overrides);
  c.speed = f.speed;
  c.safety = f.safety;
  c.parked = f.parked;
  c.supervisor = f.supervisor;
  c.localizer = f.localizer;
  c.range_noise_m = f.range_noise_m;
  c.lidar_mount = f.lidar_mount;
  const auto& g = c.vehicle.geometry;
  c.radar_mount = f.radar_mount ? *f.radar_mount : Pose2{g.length_m - g.rear_overhang_m, 0.0, 0.0};
  c.control_dt_s = f.control_dt_s;
  c.can_dbc =
      f.can_dbc.empty() ? (std::filesystem::path(f.vehicle_file).parent_path() / "evan.dbc").string() : f.can_dbc;
  c.validate();
  return c;
}

StackConfig load_stack_config(const std::string& path, const ControllerOverrides& overrides) {
  const StackFile f = parse_stack_file(path);
  try {
    return resolve_stack_file(f, overrides);
  } catch (const Error& e) {
    throw e.within(path);
  }
}

}  // namespace autodrive::stack
