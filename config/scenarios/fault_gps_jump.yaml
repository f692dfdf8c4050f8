# Fault matrix (reliability): reverse_parking.yaml (entrance -> B05 reverse-in,
# MPC) with every GPS fix 4 m off for 5 s: the gate rejects them, the van stops when no fix has been accepted for 1 s and drives on when they agree again.
# It must end in a safe state (no collision) and, after the fault, park.
name: fault_gps_jump
description: "reverse parking with every GPS fix 4 m off for 5 s: the gate rejects them, the van stops when no fix has been accepted for 1 s and drives on when they agree again."
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
target: {space: B05, direction: reverse}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 120
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
faults:
  - {type: gps_jump, start_s: 8.0, duration_s: 5.0, magnitude: 4.0}
checks: {collisions: 0, parked: true}
