#pragma once
// The stack's sections of a YAML file, read the same way in a stack file
// (stack::parse_stack_file) and inline in a scenario (sim::load_scenario).
// Private to the library's loaders.

#include <string>

#include "autodrive/core/error.hpp"
#include "autodrive/stack/config.hpp"

#include "util/yaml_fields.hpp"

namespace autodrive::stack::detail {

inline util::FieldTable speed_fields(control::SpeedProfileConfig& sp) {
  using util::set_bool;
  using util::set_number;
  return {{"max_speed_mps", set_number(sp.max_speed_mps)},
          {"max_lat_accel_mps2", set_number(sp.max_lat_accel_mps2)},
          {"max_accel_mps2", set_number(sp.max_accel_mps2)},
          {"max_decel_mps2", set_number(sp.max_decel_mps2)},
          {"min_speed_mps", set_number(sp.min_speed_mps)},
          {"stop_tolerance_m", set_number(sp.stop_tolerance_m)},
          {"max_steering_rate_radps", set_number(sp.max_steering_rate_radps)},
          {"standstill_steering_tolerance_rad", set_number(sp.standstill_steering_tolerance_rad)},
          {"stop_at_end", set_bool(sp.stop_at_end)}};
}

inline util::FieldTable safety_fields(SafetyConfig& s) {
  using util::set_number;
  return {{"emergency_decel_mps2", set_number(s.emergency_decel_mps2)},
          {"stop_margin_m", set_number(s.stop_margin_m)},
          {"lookahead_m", set_number(s.lookahead_m)},
          {"resume_delay_s", set_number(s.resume_delay_s)},
          {"planning_margin_m", set_number(s.planning_margin_m)},
          {"assumed_obstacle_depth_m", set_number(s.assumed_obstacle_depth_m)},
          {"blocked_margin_m", set_number(s.blocked_margin_m)},
          {"gps_gate_m", set_number(s.gps_gate_m)},
          {"gps_gate_growth_mps", set_number(s.gps_gate_growth_mps)},
          {"localization_timeout_s", set_number(s.localization_timeout_s)},
          {"max_tracking_error_m", set_number(s.max_tracking_error_m)},
          {"max_steering_deviation_rad", set_number(s.max_steering_deviation_rad)},
          {"steering_follow_rad", set_number(s.steering_follow_rad)},
          {"steering_fault_time_s", set_number(s.steering_fault_time_s)},
          {"close_clearance_m", set_number(s.close_clearance_m)},
          {"close_speed_mps", set_number(s.close_speed_mps)}};
}

/// `yaw_deg`: the file gives the heading tolerance in degrees.
inline util::FieldTable parked_fields(ParkedTolerance& p, double& yaw_deg) {
  using util::set_number;
  return {{"position_m", set_number(p.position_m)},
          {"yaw_deg", set_number(yaw_deg)},
          {"speed_mps", set_number(p.speed_mps)}};
}

inline util::FieldTable supervisor_fields(SupervisorConfig& s) {
  using util::set_int;
  using util::set_number;
  return {{"standstill_mps", set_number(s.standstill_mps)},
          {"monitor_speed_mps", set_number(s.monitor_speed_mps)},
          {"stall_time_s", set_number(s.stall_time_s)},
          {"max_corrections", set_int(s.max_corrections)},
          {"retry_s", set_number(s.retry_s)},
          {"blocked_wait_s", set_number(s.blocked_wait_s)},
          {"blocked_give_up_s", set_number(s.blocked_give_up_s)},
          {"imminent_margin_m", set_number(s.imminent_margin_m)},
          {"imminent_step_m", set_number(s.imminent_step_m)},
          {"escape_out_m", set_number(s.escape_out_m)},
          {"correction_straight_m", set_number(s.correction_straight_m)},
          {"plan_on_move_mps", set_number(s.plan_on_move_mps)},
          {"hold_brake_pct", set_number(s.hold_brake_pct)}};
}

/// `controller: {type: mpc|pid|pure_pursuit, config: FILE}`; the file resolved beside `file`.
inline util::FieldTable controller_fields(ControllerType& type, std::string& config_file, const std::string& file) {
  return {{"type", util::set_choice(type, {{"mpc", ControllerType::kMpc},
                                           {"pid", ControllerType::kPid},
                                           {"pure_pursuit", ControllerType::kPurePursuit}})},
          {"config", [&config_file, file](const YAML::Node& n, const std::string& w) {
             config_file = util::resolve_beside(file, util::as_string(n, w));
           }}};
}

}  // namespace autodrive::stack::detail
