#pragma once
// What configures the driving stack (what runs on the van's computer): the
// van, the planner, the controller, the speed profile, the safety limits, the
// localiser's gains and the supervisor's rules. Built from a scenario by
// sim::stack_config(), or by a host (a ROS node) from its own files.

#include <optional>
#include <string>

#include "autodrive/control/mpc.hpp"
#include "autodrive/control/pid.hpp"
#include "autodrive/control/reference.hpp"
#include "autodrive/core/pose.hpp"
#include "autodrive/hil/gate.hpp"
#include "autodrive/planning/hybrid_astar.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::stack {

enum class ControllerType { kMpc, kPid, kPurePursuit };  ///< pure pursuit: the PID's config, its lateral law

struct SafetyConfig {
  double emergency_decel_mps2{4.0};  ///< braking assumed for the stopping distance
  double stop_margin_m{1.5};         ///< added to the stopping distance
  double lookahead_m{15.0};          ///< the path is checked against what the sensors saw this far ahead
  double resume_delay_s{0.5};        ///< standstill after an emergency stop before re-planning
  double planning_margin_m{0.3};     ///< the planner's footprint is this much larger on every side
  double blocked_margin_m{0.1};      ///< the path ahead is blocked where the body grown by this would touch
  /// A seen obstacle is assumed to reach this far behind its visible face
  /// until the sensors see behind it (the obstacle layer's occluded depth).
  double assumed_obstacle_depth_m{1.0};
  /// Localisation: a GPS fix farther than gps_gate_m (+ gps_gate_growth_mps per
  /// second since the last accepted fix) from the dead-reckoned estimate is
  /// rejected; without an accepted fix for localization_timeout_s the van stops
  /// until fixes agree again.
  double gps_gate_m{1.0};
  double gps_gate_growth_mps{0.2};
  double localization_timeout_s{1.0};
  /// Beyond this cross-track error (estimate against the path) the van stops and re-plans from where it is.
  double max_tracking_error_m{1.5};
  /// Actuator monitor, while moving: a steering angle this far from the
  /// command for steering_fault_time_s stops the van (a saturated or failing
  /// EPS); so does one that does not follow: asked at least
  /// steering_follow_rad one way throughout steering_fault_time_s, it moved
  /// less than half of that towards the command (a stuck EPS under a
  /// controller that asks only a step of the steering rate beyond the
  /// measured angle, as the MPC does).
  double max_steering_deviation_rad{0.15};
  double steering_follow_rad{0.03};
  double steering_fault_time_s{0.5};
  /// Slow where it is close: where a planned path brings the bare body
  /// within close_clearance_m of an obstacle, the speed is capped, from
  /// close_speed_mps at contact rising linearly to the cruise speed at
  /// close_clearance_m (a driver creeps past a car's bumper). 0 = off.
  double close_clearance_m{0.6};
  double close_speed_mps{0.7};
  void validate() const;
};

/// When the van counts as parked: this close to a goal pose of its space, this slow.
struct ParkedTolerance {
  double position_m{0.15};
  double yaw_rad{3.0 * M_PI / 180.0};
  double speed_mps{0.05};
  void validate() const;
};

/// The supervisor's rules that are not safety limits (stack::Supervisor).
struct SupervisorConfig {
  double standstill_mps{0.05};    ///< slower than this the van stands (stall, resume)
  double monitor_speed_mps{0.1};  ///< the steering and collision-imminent monitors watch above this speed
  double stall_time_s{3.0};       ///< standing this long in AUTO without arriving: a correction
  int max_corrections{3};         ///< re-plans from where the van stands (stalled, stopped off the goal) per run
  double retry_s{1.0};            ///< after a re-plan that found no path, the next try waits this long
  /// ... and this long when the only way found crosses other parking spaces
  /// (stack::MarginPlanner::kBlockedBySpaces): the van stands and waits for
  /// the aisle to clear, as a driver would.
  double blocked_wait_s{5.0};
  /// Blocked so (no way but through other spaces) this long from the first
  /// such answer, the van gives up on its target: it stands braked and the
  /// run ends "blocked" until the operator picks another space
  /// (Stack::set_goals) or clears the aisle.
  double blocked_give_up_s{30.0};
  /// Collision imminent: the van's own arc is checked over its stopping
  /// distance plus this, at this step.
  double imminent_margin_m{0.5};
  double imminent_step_m{0.25};
  double escape_out_m{1.0};  ///< a bare-body way out is replaced by a plan with the margins this far along it
  /// A correction from where the van stopped off the goal at the end of its
  /// path ends with a straight move this long into the goal
  /// (planning::PlanRequest::final_straight_m): a short plan from beside the
  /// goal (0.3-1.7 m, one cusp) ends about as far off in heading as the van stood.
  double correction_straight_m{3.0};
  /// A plan made while the van moves faster than this starts in its direction of travel.
  double plan_on_move_mps{0.2};
  double hold_brake_pct{30.0};  ///< a parked (or finished) van holds the brake at this
  void validate() const;
};

/// Weights of the localiser's correction towards each GPS fix (a steady-state
/// Kalman filter; 1 takes each fix as it is).
struct LocalizerConfig {
  double position_gain{1.0};
  double yaw_gain{1.0};
  void validate() const;
};

/// Overrides of the controller's configuration (a test's time cap, a sweep's weights).
struct ControllerOverrides {
  double mpc_time_cap_s{0.0};  ///< > 0: the MPC's wall-clock cap per solve, and no step deadline (steps wait)
  std::optional<control::MpcWeights> mpc_weights;
  std::optional<control::QpBackend> mpc_backend;  ///< the solver of the MPC's QP
};

struct StackConfig {
  vehicle::VehicleParams vehicle;
  /// The planner's configuration; its wheelbase and steering lock are the van's (use_vehicle()).
  planning::PlannerConfig planner;
  ControllerType controller{ControllerType::kMpc};
  control::MpcConfig mpc;  ///< used when controller is kMpc
  control::PidConfig pid;  ///< used otherwise
  /// The speed profile paths are driven with (for planned paths, with the
  /// steering-rate limit of the EPS: planned_speed_profile()).
  control::SpeedProfileConfig speed;
  SafetyConfig safety;
  ParkedTolerance parked;
  SupervisorConfig supervisor;
  LocalizerConfig localizer;
  double range_noise_m{0.05};  ///< the larger range noise of the van's lidar and radar (perception)
  /// Where the range sensors sit on the van (rear-axle frame): a scan's rays start there.
  Pose2 lidar_mount{1.2, 0.0, 0.0};
  Pose2 radar_mount{3.521, 0.0, 0.0};  ///< the front bumper of the default van
  double control_dt_s{0.1};
  std::string can_dbc;  ///< the DBC of the van's bus (the drive-by-wire gate's frames)

  /// Copies the van's wheelbase and steering lock into the planner and speed profile.
  void use_vehicle();
  void apply(const ControllerOverrides& overrides);
  /// Throws autodrive::Error naming the field.
  void validate() const;
};

/// A planner's path may switch the steering quickly: the profile `speed` with
/// the EPS's steering-rate limit (with a fifth in reserve for corrections) and
/// the steer-before-moving hold at a cusp, where `speed` leaves them off.
control::SpeedProfileConfig planned_speed_profile(const control::SpeedProfileConfig& speed,
                                                  const vehicle::VehicleParams& params);

/// The drive-by-wire gate for this van and control period: its steering
/// limits, and a command timeout of 1.5 control periods (one missed step disengages).
hil::GateConfig gate_config(const StackConfig& config);

}  // namespace autodrive::stack
