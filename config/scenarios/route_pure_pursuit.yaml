# Route tracking with the pure-pursuit baseline (config/pure_pursuit.yaml), the
# second baseline beside the PID.
name: route_pure_pursuit
description: "route loop at 10 km/h, pure-pursuit baseline"
route: ../../maps/route_loop.route.yaml
vehicle: ../evan.yaml
controller: {type: pure_pursuit, config: ../pure_pursuit.yaml}
speed: {max_speed_mps: 2.778, max_lat_accel_mps2: 1.5, stop_at_end: true}
duration_s: 200
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
checks: {end_reason: finished, collisions: 0}
