# Fault matrix (reliability): reverse_parking.yaml (entrance -> B05 reverse-in,
# MPC) with no GPS fixes for 4 s while driving: the van stops when localisation is lost (1 s) and drives on when fixes return.
# It must end in a safe state (no collision) and, after the fault, park.
name: fault_gps_dropout
description: "reverse parking with no GPS fixes for 4 s while driving: the van stops when localisation is lost (1 s) and drives on when fixes return."
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
target: {space: B05, direction: reverse}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 120
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
faults:
  - {type: gps_dropout, start_s: 8.0, duration_s: 4.0}
checks: {collisions: 0, parked: true}
