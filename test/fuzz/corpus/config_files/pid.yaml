# The PID baseline (include/autodrive/control/pid.hpp): a lateral PID on the
# cross-track error with speed-normalised gains, delta = atan(L kappa) -
# (L / v^2) (kp e + ki int e + kd de/dt), and a longitudinal PID on the speed.
#
# tuning: how these gains were chosen (fair baseline, not on the lane change)
#   Grid kp in {0.1, 0.2, 0.3, 0.5, 0.8, 1.2} 1/s^2 x damping zeta in {0.7, 0.9,
#   1.1, 1.4} (kd = 2 zeta sqrt(kp), ki = 0.02 kp), each scored on (a) the first
#   60 s of the route loop (maps/route_loop) at 10 km/h and (b) a 1 m offset
#   step on a straight line at 2 m/s, both against the four-wheel plant:
#   score = RMS cross-track (a) + 0.5 * overshoot (b) + 0.02 * peak lateral
#   acceleration (a). Best: kp 0.2, zeta 1.4 (score 0.044: RMS 0.021 m, no
#   overshoot, 1.19 m/s^2). Stiffer gains track the loop more tightly (kp 1.2:
#   RMS 0.008 m) but overshoot the step by 0.5-1.4 m. The ISO 3888-2 course
#   was not used for tuning. Reproduce: `autodrive bench pid-tuning`.
name: pid
tuning: "grid search on the route loop and a 1 m step; see the comment above"
lateral_kp: 0.2
lateral_ki: 0.004
lateral_kd: 1.25
lateral_integral_limit_ms: 1.0
min_schedule_speed_mps: 1.0
speed_kp: 25.0
speed_ki: 8.0
speed_integral_limit_pct: 40.0
max_steering_rad: 0.6
max_steering_rate_radps: 0.6
max_pedal_rate_pctps: 200.0
dt_s: 0.1
