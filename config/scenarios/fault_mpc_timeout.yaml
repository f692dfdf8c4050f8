# Fault matrix (reliability): reverse_parking.yaml (entrance -> B05 reverse-in,
# MPC) with every MPC solve past its time cap for 2 s: the shifted plan, then a controlled stop, then on.
# It must end in a safe state (no collision) and, after the fault, park.
name: fault_mpc_timeout
description: "reverse parking with every MPC solve past its time cap for 2 s: the shifted plan, then a controlled stop, then on."
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
target: {space: B05, direction: reverse}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 120
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
faults:
  - {type: mpc_timeout, start_s: 8.0, duration_s: 2.0}
checks: {collisions: 0, parked: true}
