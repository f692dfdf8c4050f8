# The pure-pursuit baseline (include/autodrive/control/pid.hpp): the PID
# controller's longitudinal loop (gains of config/pid.yaml) with the pure-pursuit
# lateral law, delta = atan(2 L sin(alpha) / Ld), Ld = max(min_lookahead_m,
# lookahead_time_s |v|). The look-ahead is the common textbook choice (0.8 s of
# travel, at least 2 m), not tuned here: a tuning on the route loop like
# config/pid.yaml's is still to be done.
name: pure_pursuit
lateral_law: pure_pursuit
lookahead_time_s: 0.8
min_lookahead_m: 2.0
speed_kp: 25.0
speed_ki: 8.0
speed_integral_limit_pct: 40.0
max_steering_rad: 0.6
max_steering_rate_radps: 0.6
max_pedal_rate_pctps: 200.0
dt_s: 0.1
