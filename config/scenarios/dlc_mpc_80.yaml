# ISO 3888-2 double lane change (paper sec. 5.2, Figs. 14-15) at 80 km/h with the
# MPC (Setting 1): the course of maps/dlc.route.yaml (30 cones, 0.1 m
# grid; a touched cone is a collision and ends the run), constant reference speed,
# four-wheel plant (tyre saturation, load transfer). Compare with dlc_pid_80.yaml.
name: dlc_mpc_80
description: "ISO 3888-2 double lane change at 80 km/h, mpc"
route: ../../maps/dlc.route.yaml
vehicle: ../evan.yaml
controller: {type: mpc, config: ../mpc_setting1.yaml}
start_speed_mps: 22.2222  # entering at the test speed, after the route's 38 m run-up
speed: {max_speed_mps: 22.2222, max_lat_accel_mps2: 1000.0, max_accel_mps2: 1000.0, min_speed_mps: 22.2222, stop_at_end: false}
duration_s: 20
sim: {plant_dt_s: 0.002, control_dt_s: 0.1, seed: 1, plant: four_wheel}
# Localisation at road speed: each GPS fix blended into the dead-reckoned
# estimate (sensors.gps position_gain / yaw_gain; 1 = the raw fix). The raw
# fixes' 0.005 rad heading noise moves a 3 s prediction at 60 km/h by 0.25 m;
# measured on dlc_mpc_60: 20 of 20 seeds pass the course with these gains, 16
# of 20 with raw fixes (README, "Experiments").
sensors: {gps: {position_gain: 0.2, yaw_gain: 0.1}}
