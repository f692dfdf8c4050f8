# Route tracking with Setting 2 (comfort) of Table 1 (paper sec. 5.1, Figs. 11-13):
# one lap of the route loop (maps/route_loop.route.yaml: 90 x 40 m, four 10 m
# corners, an S-bend; about 330 m) at the paper's 10 km/h, MPC, four-wheel plant,
# GPS and odometry noise as in every scenario. Compare with route_setting1.yaml.
name: route_setting2
description: "route loop at 10 km/h, MPC Setting 2 (comfort: 62.5 % on the states)"
route: ../../maps/route_loop.route.yaml
vehicle: ../evan.yaml
controller: {type: mpc, config: ../mpc_setting2.yaml}
speed: {max_speed_mps: 2.778, max_lat_accel_mps2: 1.5, stop_at_end: true}
duration_s: 200
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
checks: {end_reason: finished, collisions: 0}
