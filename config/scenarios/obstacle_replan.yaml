# Obstacle avoidance with re-planning (paper sec. 5.2): on the way to A15 a box
# appears 3 m ahead in the aisle; the lidar and radar see it, the van stops,
# the obstacle layer updates the map, hybrid A* re-plans, and the van parks.
name: obstacle_replan
description: "entrance -> A15 reverse-in; a 1 x 2 m box appears on aisle 1 in front of the van"
map: ../../maps/parking_lot.lot.yaml
stack: ../stack.yaml   # the van's computer: vehicle, planner, controller, speed, safety
target: {space: A15, direction: reverse}
duration_s: 150
sim: {seed: 3}
obstacles:
  - {id: box, pose: {x: 30.0, y: 9.0, yaw: 0.0}, length_m: 1.0, width_m: 2.0, trigger: {x: 30.0, y: 9.5, radius_m: 7.0}}
checks: {parked: true, collisions: 0, emergency_stops: 1, replans: 1}
