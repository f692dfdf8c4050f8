# The paper's integral test (sec. 5.4), without the obstacle for now: a driver
# (the driver model) drives the van down the approach road to the lot's
# entrance in MANUAL mode and stops; the space B05 is picked; AUTO plans and
# parks reverse-in with the MPC (with one correction: it stops 0.46 m beside the
# goal, stands still for 3 s, and re-plans from there).
name: integral_manual_park
description: "MANUAL down the approach road to the entrance, then AUTO: plan and park in B05 reverse-in"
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
sim: {seed: 5}
checks: {parked: true, collisions: 0, emergency_stops: 0}
