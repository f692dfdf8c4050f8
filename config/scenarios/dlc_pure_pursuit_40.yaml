# ISO 3888-2 double lane change (paper sec. 5.2, Figs. 14-15) at 40 km/h with the
# pure-pursuit baseline: the course of maps/dlc.route.yaml (30 cones, 0.1 m
# grid; a touched cone is a collision and ends the run), constant reference speed,
# four-wheel plant (tyre saturation, load transfer). Compare with dlc_mpc_40.yaml and dlc_pid_40.yaml.
name: dlc_pure_pursuit_40
description: "ISO 3888-2 double lane change at 40 km/h, pure pursuit"
route: ../../maps/dlc.route.yaml
vehicle: ../evan.yaml
controller: {type: pure_pursuit, config: ../pure_pursuit.yaml}
start_speed_mps: 11.1111  # entering at the test speed, after the route's 38 m run-up
speed: {max_speed_mps: 11.1111, max_lat_accel_mps2: 1000.0, max_accel_mps2: 1000.0, min_speed_mps: 11.1111, stop_at_end: false}
duration_s: 20
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
# Localisation at road speed: each GPS fix blended into the dead-reckoned
# estimate (sensors.gps position_gain / yaw_gain; 1 = the raw fix). The raw
# fixes' 0.005 rad heading noise moves a 3 s prediction at 60 km/h by 0.25 m;
# measured on dlc_mpc_60: 20 of 20 seeds pass the course with these gains, 16
# of 20 with raw fixes (README, "Experiments").
sensors: {gps: {position_gain: 0.2, yaw_gain: 0.1}}
