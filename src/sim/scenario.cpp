#include "autodrive/sim/scenario.hpp"

#include <algorithm>
#include <filesystem>
#include <random>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"
#include "autodrive/stack/config_io.hpp"

#include "stack/config_fields.hpp"
#include "util/yaml_fields.hpp"

namespace autodrive::sim {

const char* to_string(FaultType t) noexcept {
  switch (t) {
    case FaultType::kGpsDropout:
      return "gps_dropout";
    case FaultType::kGpsJump:
      return "gps_jump";
    case FaultType::kRadarMiss:
      return "radar_miss";
    case FaultType::kLidarMiss:
      return "lidar_miss";
    case FaultType::kMpcTimeout:
      return "mpc_timeout";
    case FaultType::kSteeringRateLimit:
      return "steering_rate_limit";
    case FaultType::kCanLoss:
      return "can_loss";
    case FaultType::kCanCorrupt:
      return "can_corrupt";
    case FaultType::kCanDelay:
      return "can_delay";
  }
  return "?";
}

void Randomization::validate() const {
  require::in_range(start_xy_m, 0.0, 5.0, "randomize.start_xy_m");
  require::in_range(start_yaw_rad, 0.0, 0.5, "randomize.start_yaw_rad");
  require::in_range(obstacle_xy_m, 0.0, 5.0, "randomize.obstacle_xy_m");
  require::in_range(obstacle_trigger_m, 0.0, 5.0, "randomize.obstacle_trigger_m");
  require::in_range(obstacle_time_s, 0.0, 60.0, "randomize.obstacle_time_s");
}

Scenario randomized(const Scenario& sc, Pose2* start) {
  Scenario out = sc;
  if (!sc.randomize.any()) return out;
  // Its own stream, so that the sensors' noise for the same seed is unchanged.
  std::mt19937_64 rng(0x9E3779B97F4A7C15ULL ^ sc.seed);
  auto draw = [&rng](double a) { return a > 0.0 ? std::uniform_real_distribution<double>(-a, a)(rng) : 0.0; };
  const Randomization& r = sc.randomize;
  if (start != nullptr) {
    start->x_m += draw(r.start_xy_m);
    start->y_m += draw(r.start_xy_m);
    start->yaw_rad = wrap_angle(start->yaw_rad + draw(r.start_yaw_rad));
  }
  for (ScriptedObstacle& o : out.obstacles) {
    o.pose.x_m += draw(r.obstacle_xy_m);
    o.pose.y_m += draw(r.obstacle_xy_m);
    o.trigger_radius_m = std::max(0.5, o.trigger_radius_m + draw(r.obstacle_trigger_m));
    o.appear_at_s = std::max(0.0, o.appear_at_s + draw(r.obstacle_time_s));
  }
  return out;
}

void Scenario::validate() const {
  if (lot_file.empty() == route_file.empty()) throw Error("map", "give exactly one of map (a lot) or route");
  if (vehicle_file.empty()) throw Error("vehicle", "missing field");
  if (controller_file.empty()) throw Error("controller.config", "missing field");
  if (!route_file.empty()) {
    // A route is followed as it is: nothing to plan to, nothing to re-plan around.
    if (!target_space.empty() || target_pose) throw Error("target", "not used with a route");
    if (!obstacles.empty()) throw Error("obstacles", "not supported with a route (no re-planning on a route)");
    if (!manual_route.empty()) throw Error("manual", "not supported with a route");
  } else if (target_space.empty() == !target_pose.has_value()) {
    throw Error("target", "give exactly one of space or pose");
  }
  if (!target_alternatives.empty() && target_space.empty()) {
    throw Error("target.alternatives", "spaces to pick instead of a target space: give target.space");
  }
  if (start && !start->is_finite()) throw Error("start", "not finite");
  require::in_range(start_speed_mps, 0.0, 50.0, "start_speed_mps");
  speed.validate();
  require::in_range(duration_s, 0.1, 36000.0, "duration_s");
  require::in_range(plant_dt_s, 1e-4, 0.02, "sim.plant_dt_s");
  require::in_range(control_dt_s, 0.01, 1.0, "sim.control_dt_s");
  const double ratio = control_dt_s / plant_dt_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-6) {
    throw Error("sim.control_dt_s", "must be a whole multiple of sim.plant_dt_s");
  }
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const FaultType ty = faults[i].type;
    if ((ty == FaultType::kCanLoss || ty == FaultType::kCanCorrupt || ty == FaultType::kCanDelay) && can_dbc.empty()) {
      throw Error("faults[" + std::to_string(i) + "].type", std::string(to_string(ty)) + " needs the can section");
    }
  }
  gps.validate();
  if (safety.localization_timeout_s <= 1.0 / gps.rate_hz) {
    throw Error("safety.localization_timeout_s", "must exceed the GPS period (" + std::to_string(1.0 / gps.rate_hz) +
                                                     " s at sensors.gps.rate_hz " + std::to_string(gps.rate_hz) + ")");
  }
  odometry.validate();
  if (radar) radar->validate("sensors.radar");
  lidar.validate("sensors.lidar");
  for (std::size_t i = 0; i < obstacles.size(); ++i) obstacles[i].validate("obstacles[" + std::to_string(i) + "]");
  safety.validate();
  randomize.validate();
  if (!manual_route.empty()) {
    if (manual_route.size() < 2) throw Error("manual.route", "needs at least 2 points");
    driver.validate();
  }
  parked.validate();
}

namespace {

using util::FieldSetter;
using util::FieldTable;
using util::set_bool;
using util::set_int;
using util::set_number;

using util::set_pose;

FieldSetter set_pose(std::optional<Pose2>& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = util::as_pose(n, w); };
}
FieldSetter set_path(std::string& target, const std::string& file) {
  return [&target, file](const YAML::Node& n, const std::string& w) {
    target = util::resolve_beside(file, util::as_string(n, w));
  };
}
FieldSetter set_optional(std::optional<double>& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = util::as_finite(n, w); };
}
FieldSetter set_optional(std::optional<int>& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = util::as_int(n, w); };
}
FieldSetter set_optional(std::optional<bool>& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = util::as_bool(n, w); };
}
FieldSetter set_u32(std::uint32_t& target) {
  return [&target](const YAML::Node& n, const std::string& w) {
    const int v = util::as_int(n, w);
    if (v < 0) throw Error(w + util::yaml_line(n), "expected a non-negative integer");
    target = static_cast<std::uint32_t>(v);
  };
}

FieldTable range_sensor_table(RangeSensorConfig& c) {
  return {{"enabled", set_bool(c.enabled)},   {"rate_hz", set_number(c.rate_hz)},
          {"range_m", set_number(c.range_m)}, {"fov_rad", set_number(c.fov_rad)},
          {"beams", set_int(c.beams)},        {"range_noise_m", set_number(c.range_noise_m)},
          {"mount", set_pose(c.mount)}};
}

ScriptedObstacle parse_obstacle(const YAML::Node& n, const std::string& where) {
  ScriptedObstacle o;
  Pose2 trigger_pose;
  bool has_trigger = false;
  double trigger_radius = o.trigger_radius_m;
  const FieldTable trigger = {{"x", set_number(trigger_pose.x_m)},
                              {"y", set_number(trigger_pose.y_m)},
                              {"radius_m", set_number(trigger_radius)}};
  const FieldTable t = {{"id", [&o](const YAML::Node& v, const std::string& w) { o.id = util::as_string(v, w); }},
                        {"pose", set_pose(o.pose)},
                        {"length_m", set_number(o.length_m)},
                        {"width_m", set_number(o.width_m)},
                        {"appear_at_s", set_number(o.appear_at_s)},
                        {"trigger",
                         [&](const YAML::Node& v, const std::string& w) {
                           for (const char* k : {"x", "y"}) util::require_field(v, k, w);
                           util::apply_fields(v, w, trigger);
                           has_trigger = true;
                         }},
                        {"vx_mps", set_number(o.vx_mps)},
                        {"vy_mps", set_number(o.vy_mps)},
                        {"move_for_s", set_number(o.move_for_s)}};
  util::require_field(n, "pose", where);
  util::apply_fields(n, where, t);
  if (has_trigger) {
    o.trigger_point = trigger_pose.position();
    o.trigger_radius_m = trigger_radius;
  }
  if (o.id.empty()) o.id = where;
  return o;
}

Fault parse_fault(const YAML::Node& n, const std::string& where) {
  Fault f;
  const FieldTable t = {
      {"type",
       [&f] {
         std::vector<std::pair<std::string, FaultType>> names;
         for (FaultType ty : {FaultType::kGpsDropout, FaultType::kGpsJump, FaultType::kRadarMiss, FaultType::kLidarMiss,
                              FaultType::kMpcTimeout, FaultType::kSteeringRateLimit, FaultType::kCanLoss,
                              FaultType::kCanCorrupt, FaultType::kCanDelay}) {
           names.emplace_back(to_string(ty), ty);
         }
         return util::set_choice(f.type, std::move(names));
       }()},
      {"start_s", set_number(f.start_s)},
      {"duration_s", set_number(f.duration_s)},
      {"magnitude", set_number(f.magnitude)}};
  for (const char* k : {"type", "start_s", "duration_s"}) util::require_field(n, k, where);
  util::apply_fields(n, where, t);
  require::in_range(f.start_s, 0.0, 36000.0, (where + ".start_s").c_str());
  require::in_range(f.duration_s, 0.0, 36000.0, (where + ".duration_s").c_str());
  if (f.type == FaultType::kGpsJump) require::in_range(f.magnitude, -1000.0, 1000.0, (where + ".magnitude").c_str());
  if (f.type == FaultType::kSteeringRateLimit)
    require::in_range(f.magnitude, 0.0, 10.0, (where + ".magnitude").c_str());
  if (f.type == FaultType::kCanDelay) require::in_range(f.magnitude, 0.0, 10.0, where + ".magnitude");
  return f;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const YAML::Node root = util::load_yaml_file(path, "scenario");
  Scenario s;
  s.file = path;
  try {
    std::string plant = "four_wheel", direction = "auto";
    RangeSensorConfig radar = default_radar(0.0);
    bool radar_given = false;
    double yaw_deg = 3.0;
    const FieldTable controller = stack::detail::controller_fields(s.controller, s.controller_file, path);
    const FieldTable target = {
        {"space", [&](const YAML::Node& n, const std::string& w) { s.target_space = util::as_string(n, w); }},
        {"direction", [&](const YAML::Node& n, const std::string& w) { direction = util::as_string(n, w); }},
        {"alternatives",
         [&](const YAML::Node& n, const std::string& w) {
           if (!n.IsSequence()) throw Error(w + util::yaml_line(n), "expected a list of space ids");
           for (std::size_t i = 0; i < n.size(); ++i) {
             s.target_alternatives.push_back(util::as_string(n[i], w + "[" + std::to_string(i) + "]"));
           }
         }},
        {"pose", set_pose(s.target_pose)}};
    const FieldTable speed = stack::detail::speed_fields(s.speed);
    const FieldTable sim = {
        {"plant_dt_s", set_number(s.plant_dt_s)},
        {"control_dt_s", set_number(s.control_dt_s)},
        {"seed", set_u32(s.seed)},
        {"plant", [&](const YAML::Node& n, const std::string& w) { plant = util::as_string(n, w); }}};
    const FieldTable gps = {{"rate_hz", set_number(s.gps.rate_hz)},
                            {"position_noise_m", set_number(s.gps.position_noise_m)},
                            {"yaw_noise_rad", set_number(s.gps.yaw_noise_rad)},
                            {"position_gain", set_number(s.gps.position_gain)},
                            {"yaw_gain", set_number(s.gps.yaw_gain)}};
    const FieldTable odom = {{"speed_noise_mps", set_number(s.odometry.speed_noise_mps)},
                             {"yaw_rate_noise_radps", set_number(s.odometry.yaw_rate_noise_radps)}};
    const FieldTable radar_t = range_sensor_table(radar);
    const FieldTable lidar_t = range_sensor_table(s.lidar);
    const FieldTable sensors = {{"gps", util::nested(gps)},
                                {"odometry", util::nested(odom)},
                                {"radar",
                                 [&](const YAML::Node& n, const std::string& w) {
                                   util::apply_fields(n, w, radar_t);
                                   radar_given = true;
                                 }},
                                {"lidar", util::nested(lidar_t)}};
    const FieldTable safety = stack::detail::safety_fields(s.safety);
    const FieldTable supervisor = stack::detail::supervisor_fields(s.supervisor);
    Randomization& rz = s.randomize;
    const FieldTable randomize = {{"start_xy_m", set_number(rz.start_xy_m)},
                                  {"start_yaw_rad", set_number(rz.start_yaw_rad)},
                                  {"obstacle_xy_m", set_number(rz.obstacle_xy_m)},
                                  {"obstacle_trigger_m", set_number(rz.obstacle_trigger_m)},
                                  {"obstacle_time_s", set_number(rz.obstacle_time_s)}};
    const FieldTable can = {{"dbc", set_path(s.can_dbc, path)}};
    DriverModelConfig& d = s.driver;
    const FieldTable driver = {{"cruise_speed_mps", set_number(d.cruise_speed_mps)},
                               {"lookahead_m", set_number(d.lookahead_m)},
                               {"reaction_time_s", set_number(d.reaction_time_s)},
                               {"steering_smoothing_s", set_number(d.steering_smoothing_s)},
                               {"stop_decel_mps2", set_number(d.stop_decel_mps2)}};
    const FieldTable manual = {{"route",
                                [&](const YAML::Node& n, const std::string& w) {
                                  if (!n.IsSequence()) throw Error(w + util::yaml_line(n), "expected a list of [x, y]");
                                  for (std::size_t i = 0; i < n.size(); ++i) {
                                    s.manual_route.push_back(util::as_point(n[i], w + "[" + std::to_string(i) + "]"));
                                  }
                                }},
                               {"driver", util::nested(driver)}};
    const FieldTable parked = stack::detail::parked_fields(s.parked, yaw_deg);
    const FieldTable checks = {
        {"parked", set_optional(s.checks.parked)},
        {"emergency_stops", set_optional(s.checks.emergency_stops)},
        {"replans", set_optional(s.checks.replans)},
        {"collisions", set_optional(s.checks.collisions)},
        {"max_cross_track_m", set_optional(s.checks.max_cross_track_m)},
        {"min_clearance_m", set_optional(s.checks.min_clearance_m)},
        {"end_reason", [&](const YAML::Node& n, const std::string& w) { s.checks.end_reason = util::as_string(n, w); }},
        {"space", [&](const YAML::Node& n, const std::string& w) { s.checks.space = util::as_string(n, w); }}};
    const FieldTable top = {
        {"name", [&](const YAML::Node& n, const std::string& w) { s.name = util::as_string(n, w); }},
        {"description", util::ignore_field()},
        {"map", set_path(s.lot_file, path)},
        {"route", set_path(s.route_file, path)},
        {"vehicle", set_path(s.vehicle_file, path)},
        {"planner", set_path(s.planner_file, path)},
        {"controller", util::nested(controller)},
        {"start", set_pose(s.start)},
        {"start_speed_mps", set_number(s.start_speed_mps)},
        {"target", util::nested(target)},
        {"speed", util::nested(speed)},
        {"duration_s", set_number(s.duration_s)},
        {"sim", util::nested(sim)},
        {"sensors", util::nested(sensors)},
        {"obstacles",
         [&](const YAML::Node& n, const std::string& w) {
           if (!n.IsSequence()) throw Error(w + util::yaml_line(n), "expected a list");
           for (std::size_t i = 0; i < n.size(); ++i) {
             s.obstacles.push_back(parse_obstacle(n[i], w + "[" + std::to_string(i) + "]"));
           }
         }},
        {"safety", util::nested(safety)},
        {"supervisor", util::nested(supervisor)},
        {"stack", util::ignore_field()},  // read first (below)
        {"faults",
         [&](const YAML::Node& n, const std::string& w) {
           if (!n.IsSequence()) throw Error(w + util::yaml_line(n), "expected a list");
           for (std::size_t i = 0; i < n.size(); ++i) {
             s.faults.push_back(parse_fault(n[i], w + "[" + std::to_string(i) + "]"));
           }
         }},
        {"randomize", util::nested(randomize)},
        {"can", util::nested(can)},
        {"manual", util::nested(manual)},
        {"parked", util::nested(parked)},
        {"checks", util::nested(checks)}};
    if (!root.IsMap()) throw Error(util::yaml_line(root), "expected a map of the scenario's fields");
    if (const YAML::Node file = root["stack"]) {
      // The stack's sections from its own file: none of them here too.
      s.stack_file = util::resolve_beside(path, util::as_string(file, "stack"));
      for (const char* k : {"vehicle", "planner", "controller", "speed", "safety", "parked", "supervisor"}) {
        if (root[k]) throw Error(std::string(k) + util::yaml_line(root[k]), "given by the stack file " + s.stack_file);
      }
      if (root["sim"] && root["sim"].IsMap() && root["sim"]["control_dt_s"]) {
        throw Error("sim.control_dt_s", "given by the stack file " + s.stack_file + " (control_dt_s)");
      }
      if (root["sensors"] && root["sensors"].IsMap() && root["sensors"]["gps"] && root["sensors"]["gps"].IsMap()) {
        for (const char* k : {"position_gain", "yaw_gain"}) {
          if (root["sensors"]["gps"][k]) {
            throw Error(std::string("sensors.gps.") + k, "given by the stack file " + s.stack_file + " (localizer)");
          }
        }
      }
      const stack::StackFile f = stack::parse_stack_file(s.stack_file);
      s.vehicle_file = f.vehicle_file;
      s.planner_file = f.planner_file;
      s.controller = f.controller;
      s.controller_file = f.controller_file;
      s.speed = f.speed;
      s.safety = f.safety;
      s.parked = f.parked;
      yaw_deg = f.parked.yaw_rad * 180.0 / M_PI;
      s.supervisor = f.supervisor;
      s.gps.position_gain = f.localizer.position_gain;
      s.gps.yaw_gain = f.localizer.yaw_gain;
      s.control_dt_s = f.control_dt_s;
    } else {
      for (const char* k : {"vehicle", "controller"}) util::require_field(root, k, "");
    }
    if (!root["route"]) util::require_field(root, "target", "");
    util::apply_fields(root, "", top);
    if (plant == "four_wheel") {
      s.plant = vehicle::BodyModel::kFourWheel;
    } else if (plant == "dynamic_bicycle") {
      s.plant = vehicle::BodyModel::kDynamicBicycle;
    } else {
      throw Error("sim.plant", "expected four_wheel or dynamic_bicycle, got '" + plant + "'");
    }
    s.target_direction = planning::parse_parking_choice(direction, "target.direction");
    if (radar_given) s.radar = radar;
    s.parked.yaw_rad = yaw_deg * M_PI / 180.0;
    if (s.name.empty()) s.name = std::filesystem::path(path).stem().string();
    s.validate();
  } catch (const Error& e) {
    throw e.within(path);
  }
  return s;
}

stack::StackConfig stack_config(const Scenario& sc, const stack::ControllerOverrides& overrides) {
  // The scenario's stack sections as a stack file's, resolved the same way.
  stack::StackFile f;
  f.file = sc.file;
  f.vehicle_file = sc.vehicle_file;
  f.planner_file = sc.planner_file;
  f.controller = sc.controller;
  f.controller_file = sc.controller_file;
  f.can_dbc = sc.can_dbc;
  f.speed = sc.speed;
  f.safety = sc.safety;
  f.parked = sc.parked;
  f.supervisor = sc.supervisor;
  f.localizer = {sc.gps.position_gain, sc.gps.yaw_gain};
  const double radar_noise_m = sc.radar ? sc.radar->range_noise_m : default_radar(0.0).range_noise_m;
  f.range_noise_m = std::max(sc.lidar.range_noise_m, radar_noise_m);
  f.lidar_mount = sc.lidar.mount;
  if (sc.radar) f.radar_mount = sc.radar->mount;  // else the front bumper, as default_radar()
  f.control_dt_s = sc.control_dt_s;
  return stack::resolve_stack_file(f, overrides);
}

RangeSensorConfig radar_config(const Scenario& sc, const vehicle::VehicleParams& params) {
  return sc.radar ? *sc.radar : default_radar(params.geometry.length_m - params.geometry.rear_overhang_m);
}

std::string can_dbc_file(const Scenario& sc) {
  if (!sc.can_dbc.empty()) return sc.can_dbc;
  return (std::filesystem::path(sc.vehicle_file).parent_path() / "evan.dbc").string();
}

}  // namespace autodrive::sim
