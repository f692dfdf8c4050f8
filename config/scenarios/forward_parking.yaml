# Forward parking from the lot's entrance into A08 with the MPC (paper sec. 5.1).
name: forward_parking
description: "entrance -> A08 forward-in, MPC Setting 1 (parking scales), four-wheel plant"
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
target: {space: A08, direction: forward}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 90
sim: {seed: 2}
checks: {parked: true, collisions: 0, emergency_stops: 0, replans: 0}
