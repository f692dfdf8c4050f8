# Fault matrix (reliability): reverse_parking.yaml (entrance -> B05 reverse-in,
# MPC) with a steering actuator that turns at 0.05 rad/s (a twelfth of its rate) for 8 s: past 1.5 m of tracking error the van stops and re-plans.
# It must end in a safe state (no collision) and, after the fault, park.
name: fault_steering_rate
description: "reverse parking with a steering actuator that turns at 0.05 rad/s (a twelfth of its rate) for 8 s: past 1.5 m of tracking error the van stops and re-plans."
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
target: {space: B05, direction: reverse}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 120
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
faults:
  - {type: steering_rate_limit, start_s: 6.0, duration_s: 8.0, magnitude: 0.05}
checks: {collisions: 0, parked: true}
