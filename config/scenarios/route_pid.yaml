# Route tracking with the PID baseline (config/pid.yaml, tuned on this loop and a
# step, see its header): the reference for the energy study's improvement, eq. (33).
name: route_pid
description: "route loop at 10 km/h, PID baseline"
route: ../../maps/route_loop.route.yaml
vehicle: ../evan.yaml
controller: {type: pid, config: ../pid.yaml}
speed: {max_speed_mps: 2.778, max_lat_accel_mps2: 1.5, stop_at_end: true}
duration_s: 200
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
checks: {end_reason: finished, collisions: 0}
