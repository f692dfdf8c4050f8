# Reverse parking from the lot's entrance into B05 with the MPC (paper sec. 5.1).
name: reverse_parking
description: "entrance -> B05 reverse-in, MPC Setting 1 (parking scales), four-wheel plant"
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
target: {space: B05, direction: reverse}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 90
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
checks: {parked: true, collisions: 0, emergency_stops: 0, replans: 0}
