# Fault matrix (reliability): reverse_parking_can.yaml (entrance -> B05
# reverse-in, MPC, every command through the CAN loop to the rig emulator) with
# every command frame to the rig lost for 1.5 s: the rig's watchdog brakes after 0.25 s.
# It must end without a collision and, after the fault, park.
name: fault_can_loss
description: "reverse parking through CAN with every command frame to the rig lost for 1.5 s: the rig's watchdog brakes after 0.25 s."
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
target: {space: B05, direction: reverse}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 120
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
can: {dbc: ../evan.dbc}
faults:
  - {type: can_loss, start_s: 8.0, duration_s: 1.5}
checks: {collisions: 0, parked: true}
