# The paper's integral test (sec. 5.4, Figs. 18-21), the project's main job: a
# driver (the driver model) drives the van down the approach road to the lot's
# entrance in MANUAL mode and stops; the space B05 is picked (in RViz: a click,
# see ros/README.md); AUTO plans and drives; on aisle 1 a box appears in front
# of the van, the radar and lidar see it, the van makes an emergency stop, the
# obstacle layer updates the planner's map, hybrid A* re-plans around the box,
# and the van passes it and parks reverse-in. Monte Carlo over seeds with the
# randomisation below: config/sweeps/integral_monte_carlo.yaml.
# The van keeps to the aisles (the lot's space_crossing: forbid): stopped
# before the box it swerves past it inside aisle 1
# (docs/planning.md#keeping-to-the-aisles).
name: integral
description: "MANUAL to the entrance, AUTO to B05, a box appears: emergency stop, re-plan, pass, park reverse-in"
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
