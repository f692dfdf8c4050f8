# Obstacle avoidance with re-planning (paper sec. 5.2): on the way to A15 a box
# appears 3 m ahead in the aisle; the lidar and radar see it, the van stops,
# the obstacle layer updates the map, hybrid A* re-plans, and the van parks.
name: obstacle_replan
description: "entrance -> A15 reverse-in; a 1 x 2 m box appears on aisle 1 in front of the van"
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
target: {space: A15, direction: reverse}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 150
sim: {seed: 3}
obstacles:
  - {id: box, pose: {x: 30.0, y: 9.0, yaw: 0.0}, length_m: 1.0, width_m: 2.0, trigger: {x: 30.0, y: 9.5, radius_m: 7.0}}
safety: {emergency_decel_mps2: 4.0, stop_margin_m: 3.0, lookahead_m: 15.0}
checks: {parked: true, collisions: 0, emergency_stops: 1, replans: 1}
