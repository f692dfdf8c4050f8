#include "autodrive/stack/config.hpp"

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::stack {

void SafetyConfig::validate() const {
  require::in_range(emergency_decel_mps2, 0.5, 10.0, "safety.emergency_decel_mps2");
  require::non_negative(stop_margin_m, "safety.stop_margin_m");
  require::positive(lookahead_m, "safety.lookahead_m");
  require::non_negative(resume_delay_s, "safety.resume_delay_s");
  require::in_range(planning_margin_m, 0.0, 2.0, "safety.planning_margin_m");
  require::in_range(assumed_obstacle_depth_m, 0.0, 10.0, "safety.assumed_obstacle_depth_m");
  require::in_range(blocked_margin_m, 0.0, planning_margin_m, "safety.blocked_margin_m");
  require::in_range(gps_gate_m, 0.05, 100.0, "safety.gps_gate_m");
  require::in_range(gps_gate_growth_mps, 0.0, 10.0, "safety.gps_gate_growth_mps");
  require::in_range(localization_timeout_s, 0.1, 60.0, "safety.localization_timeout_s");
  require::in_range(max_tracking_error_m, 0.1, 100.0, "safety.max_tracking_error_m");
  require::in_range(max_steering_deviation_rad, 0.01, 2.0, "safety.max_steering_deviation_rad");
  require::in_range(steering_follow_rad, 0.005, 1.0, "safety.steering_follow_rad");
  require::in_range(steering_fault_time_s, 0.0, 10.0, "safety.steering_fault_time_s");
  require::in_range(close_clearance_m, 0.0, 10.0, "safety.close_clearance_m");
  require::in_range(close_speed_mps, 0.1, 50.0, "safety.close_speed_mps");
}

void ParkedTolerance::validate() const {
  require::positive(position_m, "parked.position_m");
  require::positive(yaw_rad, "parked.yaw_deg");
  require::positive(speed_mps, "parked.speed_mps");
}

void SupervisorConfig::validate() const {
  require::in_range(standstill_mps, 0.001, 1.0, "supervisor.standstill_mps");
  require::in_range(monitor_speed_mps, 0.0, 5.0, "supervisor.monitor_speed_mps");
  require::in_range(stall_time_s, 0.1, 60.0, "supervisor.stall_time_s");
  if (max_corrections < 0 || max_corrections > 100) {
    throw Error("supervisor.max_corrections", "must be in [0, 100], got " + std::to_string(max_corrections));
  }
  require::in_range(retry_s, 0.01, 60.0, "supervisor.retry_s");
  require::in_range(blocked_wait_s, 0.01, 600.0, "supervisor.blocked_wait_s");
  require::in_range(blocked_give_up_s, blocked_wait_s, 3600.0, "supervisor.blocked_give_up_s");
  require::in_range(imminent_margin_m, 0.0, 10.0, "supervisor.imminent_margin_m");
  require::in_range(imminent_step_m, 0.05, 2.0, "supervisor.imminent_step_m");
  require::in_range(escape_out_m, 0.0, 20.0, "supervisor.escape_out_m");
  require::in_range(correction_straight_m, 0.0, 20.0, "supervisor.correction_straight_m");
  require::in_range(plan_on_move_mps, 0.0, 5.0, "supervisor.plan_on_move_mps");
  require::in_range(hold_brake_pct, 0.0, 100.0, "supervisor.hold_brake_pct");
}

void LocalizerConfig::validate() const {
  require::in_range(position_gain, 0.01, 1.0, "localizer.position_gain");
  require::in_range(yaw_gain, 0.01, 1.0, "localizer.yaw_gain");
}

void StackConfig::use_vehicle() {
  planner.wheelbase_m = vehicle.geometry.wheelbase_m;
  planner.max_steering_rad = vehicle.steering.max_angle_rad;
}

void StackConfig::apply(const ControllerOverrides& o) {
  if (o.mpc_time_cap_s > 0.0) {  // a test's cap: its steps wait for their solves
    mpc.solver.max_cpu_time_s = o.mpc_time_cap_s;
    mpc.solver.deadline_s = 0.0;
  }
  if (o.mpc_weights) mpc.weights = *o.mpc_weights;  // validated with the rest
  if (o.mpc_backend) mpc.solver.backend = *o.mpc_backend;
}

void StackConfig::validate() const {
  vehicle.validate();
  planner.validate();
  if (controller == ControllerType::kMpc) {
    mpc.validate();
  } else {
    pid.validate();
  }
  speed.validate();
  safety.validate();
  parked.validate();
  supervisor.validate();
  localizer.validate();
  require::non_negative(range_noise_m, "perception.range_noise_m");
  if (!lidar_mount.is_finite()) throw Error("perception.lidar_mount", "not finite");
  if (!radar_mount.is_finite()) throw Error("perception.radar_mount", "not finite");
  require::in_range(control_dt_s, 0.01, 1.0, "control_dt_s");
}

control::SpeedProfileConfig planned_speed_profile(const control::SpeedProfileConfig& speed,
                                                  const vehicle::VehicleParams& params) {
  control::SpeedProfileConfig s = speed;
  if (s.max_steering_rate_radps == 0.0) {
    s.max_steering_rate_radps = 0.8 * params.steering.max_rate_radps;  // with a fifth in reserve for corrections
    s.wheelbase_m = params.geometry.wheelbase_m;
  }
  if (s.standstill_steering_tolerance_rad == 0.0) {
    s.standstill_steering_tolerance_rad = 0.05;  // turn the wheel at a cusp before moving off
    s.wheelbase_m = params.geometry.wheelbase_m;
  }
  return s;
}

hil::GateConfig gate_config(const StackConfig& config) {
  hil::GateConfig gc;
  gc.max_steer_rad = config.vehicle.steering.max_angle_rad;
  gc.max_steer_rate_radps = config.vehicle.steering.max_rate_radps;
  gc.command_timeout_s = 1.5 * config.control_dt_s;
  return gc;
}

}  // namespace autodrive::stack
