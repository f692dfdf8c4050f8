#include "autodrive/sim/stack.hpp"

#include <cstdio>

#include "autodrive/control/config_io.hpp"
#include "autodrive/control/pid.hpp"
#include "autodrive/planning/config_io.hpp"

namespace autodrive::sim {

RangeSensorConfig radar_config(const Scenario& sc, const vehicle::VehicleParams& params) {
  return sc.radar ? *sc.radar : default_radar(params.geometry.length_m - params.geometry.rear_overhang_m);
}

collision::Footprint van_footprint(const vehicle::VehicleParams& params) {
  const auto& g = params.geometry;
  return collision::Footprint::from_dimensions(g.wheelbase_m, g.front_overhang_m(), g.rear_overhang_m, g.width_m);
}

planning::PlannerConfig planner_config(const Scenario& sc, const vehicle::VehicleParams& params) {
  planning::PlannerConfig c =
      sc.planner_file.empty() ? planning::PlannerConfig{} : planning::load_planner_config(sc.planner_file);
  c.wheelbase_m = params.geometry.wheelbase_m;
  c.max_steering_rad = params.steering.max_angle_rad;
  return c;
}

collision::Footprint planning_footprint(const Scenario& sc, const vehicle::VehicleParams& params) {
  collision::Footprint f = van_footprint(params);
  f.margin_m = sc.safety.planning_margin_m;
  return f;
}

std::unique_ptr<control::Controller> make_controller(const Scenario& sc, const vehicle::VehicleParams& params,
                                                     const ControllerOverrides& o) {
  if (sc.controller != ControllerType::kMpc) {
    control::PidConfig c = control::load_pid_config(sc.controller_file);
    if (sc.controller == ControllerType::kPurePursuit) c.lateral_law = control::LateralLaw::kPurePursuit;
    return std::make_unique<control::PidController>(params, c);
  }
  control::MpcConfig mc = control::load_mpc_config(sc.controller_file);
  if (o.mpc_time_cap_s > 0.0) mc.solver.max_cpu_time_s = o.mpc_time_cap_s;
  if (o.mpc_weights) mc.weights = *o.mpc_weights;  // the controller validates them
  return std::make_unique<control::MpcController>(params, mc);
}

control::SpeedProfileConfig speed_profile(const Scenario& sc, const vehicle::VehicleParams& params) {
  control::SpeedProfileConfig speed = sc.speed;
  // A planner's path may switch the steering quickly; a route's reference is
  // smooth and its scenario states the speed it is driven at.
  if (sc.route_file.empty() && speed.max_steering_rate_radps == 0.0) {
    speed.max_steering_rate_radps = 0.8 * params.steering.max_rate_radps;  // with a fifth in reserve for corrections
    speed.wheelbase_m = params.geometry.wheelbase_m;
  }
  if (sc.route_file.empty() && speed.standstill_steering_tolerance_rad == 0.0) {
    speed.standstill_steering_tolerance_rad = 0.05;  // turn the wheel at a cusp before moving off
    speed.wheelbase_m = params.geometry.wheelbase_m;
  }
  return speed;
}

std::vector<Pose2> target_goals(const Scenario& sc, const map::ParkingLot& lot, const vehicle::VehicleParams& params) {
  if (sc.target_pose) return {*sc.target_pose};
  return planning::parking_goals(lot.space(sc.target_space), sc.target_direction, planning_footprint(sc, params));
}

MarginPlanner::MarginPlanner(const Scenario& sc, const vehicle::VehicleParams& params, const map::OccupancyGrid& grid)
    : config_(planner_config(sc, params)),
      thin_(van_footprint(params)),
      margin_m_(sc.safety.planning_margin_m),
      grid_(grid),
      primary_(config_, planning_footprint(sc, params), grid) {
  thin_.margin_m = sc.safety.blocked_margin_m;
}

MarginPlanner::Outcome MarginPlanner::plan(const planning::PlanRequest& request) {
  Outcome o;
  o.result = primary_.plan(request);
  o.time_ms = o.result.stats.time_ms;
  if (o.result.solved() || o.result.status == planning::PlanStatus::kCancelled || thin_.margin_m >= margin_m_) {
    return o;
  }
  if (!thin_planner_) thin_planner_.emplace(config_, thin_, grid_);
  char b[200];
  std::snprintf(b, sizeof b, " (margin %.2f m; with %.2f m: %s)", thin_.margin_m, margin_m_,
                o.result.message.empty() ? planning::to_string(o.result.status) : o.result.message.c_str());
  o.note = b;
  o.result = thin_planner_->plan(request);
  o.time_ms += o.result.stats.time_ms;
  return o;
}

void MarginPlanner::update_grid(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed) {
  grid_ = grid;
  primary_.update_grid(grid, changed);
  if (thin_planner_) thin_planner_->update_grid(grid, changed);
}

}  // namespace autodrive::sim
