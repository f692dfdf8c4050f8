# The driving stack of the e-van: what runs on its computer (stack::StackConfig;
# loaded by stack::load_stack_config, the ROS car-side nodes' ~stack, and
# scenarios that say `stack: ../stack.yaml`). Paths are relative to this file.
# Every section but vehicle and controller is optional (defaults in
# include/autodrive/stack/config.hpp); the names are those of a scenario's
# sections (config/scenarios/README.md).
name: evan_stack
vehicle: evan.yaml
planner: planner.yaml
controller: {type: mpc, config: mpc_setting1_parking.yaml}
control_dt_s: 0.1
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
# The stop margin before a blocked path is 3 m (the default 1.5 m is for lots without obstacles appearing).
safety: {emergency_decel_mps2: 4.0, stop_margin_m: 3.0, lookahead_m: 15.0}
parked: {position_m: 0.15, yaw_deg: 3.0, speed_mps: 0.05}
supervisor:
  standstill_mps: 0.05        # slower than this the van stands
  stall_time_s: 3.0           # standing in AUTO without arriving this long: a new plan from there
  max_corrections: 3
  retry_s: 1.0                # a re-plan that found nothing is retried after this
  blocked_wait_s: 5.0         # ... and after this when the only way crosses other parking spaces
  blocked_give_up_s: 30.0     # blocked so this long: give up on the space, stand until another is picked
localizer: {position_gain: 1.0, yaw_gain: 1.0}   # 1: each GPS fix as it is
# The larger range noise of the lidar (0.02 m) and the radar (0.05 m); where they sit (rear-axle frame).
perception: {range_noise_m: 0.05, lidar_mount: {x: 1.2, y: 0.0, yaw: 0.0}, radar_mount: {x: 3.521, y: 0.0, yaw: 0.0}}
can: {dbc: evan.dbc}
