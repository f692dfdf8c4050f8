# Obstacle avoidance with re-planning on a straight aisle (paper sec. 5.2): the
# van drives east along aisle 1 to a pose 35 m ahead; a 1 x 1.5 m box appears
# 4 m in front of it; lidar and radar see it, the van makes an emergency stop,
# the obstacle layer updates the planner's map, hybrid A* re-plans around the
# box, and the van drives on to the goal (MPC; seeds 1-6: one emergency stop,
# one re-plan each, parked within 0.05 m).
name: aisle_obstacle
description: "aisle 1 east, a box appears in front of the van: emergency stop, re-plan, arrive"
map: ../../maps/parking_lot.lot.yaml
stack: ../stack.yaml   # the van's computer: vehicle, planner, controller, speed, safety
start: {x: 12.0, y: 9.5, yaw: 0.0}
target: {pose: {x: 47.0, y: 9.5, yaw: 0.0}}
duration_s: 90
sim: {seed: 4}
obstacles:
  - {id: box, pose: {x: 26.0, y: 9.3, yaw: 0.0}, length_m: 1.0, width_m: 1.5, trigger: {x: 26.0, y: 9.5, radius_m: 7.5}}
checks: {parked: true, collisions: 0, emergency_stops: 1, replans: 1}
