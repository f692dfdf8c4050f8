# reverse_parking through the CAN loop: the MPC's commands pass the drive-by-wire
# gate and a CAN bus (config/evan.dbc, in-process) to an emulator of the EPS and
# pedal box, whose decoded commands drive the plant; the run folder gets can.log.
name: reverse_parking_can
description: "entrance -> B05 reverse-in, MPC Setting 1 (parking scales), four-wheel plant"
map: ../../maps/parking_lot.lot.yaml
vehicle: ../evan.yaml
planner: ../planner.yaml
controller: {type: mpc, config: ../mpc_setting1_parking.yaml}
target: {space: B05, direction: reverse}
speed: {max_speed_mps: 2.0, max_lat_accel_mps2: 1.0}
duration_s: 90
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
can: {dbc: ../evan.dbc}
checks: {parked: true, collisions: 0, emergency_stops: 0, replans: 0}
