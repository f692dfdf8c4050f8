# Fault matrix (reliability): aisle_obstacle.yaml (a box appears in front of the
# van on aisle 1) with the radar blind for 3 s and the lidar for 0.5 s while
# the box appears: the obstacle layer keeps what was seen; the van must stop
# before the box and drive around it.
name: fault_sensor_miss
description: "aisle obstacle with radar scans lost for 3 s and lidar scans for 0.5 s as the box appears"
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
start: {x: 12.0, y: 9.5, yaw: 0.0}
target: {pose: {x: 47.0, y: 9.5, yaw: 0.0}}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 90
sim: {seed: 4}
obstacles:
  - {id: box, pose: {x: 26.0, y: 9.3, yaw: 0.0}, length_m: 1.0, width_m: 1.5, trigger: {x: 26.0, y: 9.5, radius_m: 7.5}}
safety: {emergency_decel_mps2: 4.0, stop_margin_m: 3.0, lookahead_m: 15.0}
faults:
  - {type: radar_miss, start_s: 2.0, duration_s: 3.0}
  - {type: lidar_miss, start_s: 3.5, duration_s: 0.5}
checks: {collisions: 0, parked: true}
