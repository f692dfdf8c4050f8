# The integral test (integral.yaml) on the shipped lot, keeping to the aisles:
# after the emergency stop the van backs into the west connector and passes
# the box inside aisle 1 (a three-point turn beside B01's parked car) instead
# of swinging through the empty spaces B02 and B03.
name: integral_aisles
description: "the integral test keeping to the aisles: emergency stop, a three-point turn in the connector, pass the box in the aisle, park"
map: ../../maps/parking_lot.lot.yaml
stack: ../stack.yaml   # the van's computer: vehicle, planner, controller, speed, safety
start: {x: 3.0, y: 40.0, yaw: -1.5707963}
manual:
  route: [[3.0, 40.0], [3.0, 14.0], [4.0, 11.0], [6.0, 9.7], [7.5, 9.5]]
  driver: {cruise_speed_mps: 3.0, lookahead_m: 4.0, reaction_time_s: 0.3}
target: {space: B05, direction: reverse}
duration_s: 150
sim: {seed: 7}
obstacles:
  - {id: box, pose: {x: 19.0, y: 9.3, yaw: 0.0}, length_m: 1.0, width_m: 1.5, trigger: {x: 19.0, y: 9.5, radius_m: 7.5}}
# Monte Carlo (the seed draws these, uniform in +-): start +-0.3 m / +-0.05 rad,
# the box +-0.5 m, its trigger radius +-1 m; the sensor noise is the seed's too.
randomize: {start_xy_m: 0.3, start_yaw_rad: 0.05, obstacle_xy_m: 0.5, obstacle_trigger_m: 1.0}
checks: {parked: true, collisions: 0, emergency_stops: 1}
