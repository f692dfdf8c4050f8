# The integral test (integral.yaml) through the CAN loop (config/evan.dbc,
# in-process bus, can.log in the run folder): in MANUAL the driver model sits at
# the rig: its hand wheel (STEERING_WHEEL, steering ratio from the vehicle file)
# and pedals (PEDAL_STATUS) go on the bus and the van gets what the car computer
# reads of them; at the entrance the driver lets go and the drive-by-wire gate
# engages AUTO; the MPC's commands then go gate -> STEER_CMD / PEDAL_CMD -> the
# rig's emulator -> the plant. The rest is integral.yaml's: the box, the
# emergency stop, the re-plan, reverse-in to B05.
name: integral_hil
description: "Through the CAN loop: MANUAL at the rig's wheel and pedals to the entrance, AUTO to B05, a box appears: emergency stop, re-plan, pass, park reverse-in"
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
start: {x: 3.0, y: 40.0, yaw: -1.5707963}
manual:
  route: [[3.0, 40.0], [3.0, 14.0], [4.0, 11.0], [6.0, 9.7], [7.5, 9.5]]
  driver: {cruise_speed_mps: 3.0, lookahead_m: 4.0, reaction_time_s: 0.3}
target: {space: B05, direction: reverse}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 150
sim: {seed: 7}
obstacles:
  - {id: box, pose: {x: 19.0, y: 9.3, yaw: 0.0}, length_m: 1.0, width_m: 1.5, trigger: {x: 19.0, y: 9.5, radius_m: 7.5}}
can: {dbc: ../evan.dbc}
safety: {emergency_decel_mps2: 4.0, stop_margin_m: 3.0, lookahead_m: 15.0}
# Monte Carlo (the seed draws these, uniform in +-): start +-0.3 m / +-0.05 rad,
# the box +-0.5 m, its trigger radius +-1 m; the sensor noise is the seed's too.
randomize: {start_xy_m: 0.3, start_yaw_rad: 0.05, obstacle_xy_m: 0.5, obstacle_trigger_m: 1.0}
checks: {parked: true, collisions: 0, emergency_stops: 1}
