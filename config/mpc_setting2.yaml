# MPC, Setting 2 (comfort) of the seed paper's Table 1, as its text describes it
# (sec. 5.1): 62.5 % of the weight on the vehicle states. The text gives only the
# sums w_p + w_pdot = 20 and w_delta + w_ddelta = 17.5; we split each pair evenly.
# Weights are percent; each term of eq. (30) is (term / scale)^2, see `scales`.
name: mpc_setting2
weights: {w_et: 17.5, w_epsi: 17.5, w_v: 12.5, w_vdelta: 15.0, w_p: 10.0, w_pdot: 10.0, w_delta: 8.75, w_ddelta: 8.75}
scales:
  cross_track_m: 0.35            # closed-loop trials: 1 m sluggish, 0.25 m overshoots, 0.35 m none
  heading_rad: 0.1
  pedal_pct: 100.0
  pedal_step_pct: 10.0
  steering_rad: 0.6              # full lock
  steering_step_rad: 0.06        # EPS rate 0.6 rad/s x 0.1 s
  speed_steering_mps_rad: 1.0
  speed_mps: 1.0
model: auto                      # kinematic below switch_speed_mps, dynamic above
switch_speed_mps: 5.0
tyres: saturated                 # of the dynamic model: tanh at mu x each wheel's load (linear: eq. 4)
horizon: 30                      # the paper uses 20-40 waypoints
dt_s: 0.1                        # 10 Hz (paper sec. 5)
max_steering_rad: 0.6
max_steering_rate_radps: 0.6
max_pedal_rate_pctps: 200.0
lane_half_width_m: 1.0           # soft bound on |cross-track error| (eq. 31)
slack_weight: 1000.0
slack_linear_weight: 100.0
solver:
  backend: ipopt                  # or qpoases (docs/control.md: same optimum, about 8x faster at N = 30)
  max_iterations: 100            # Ipopt's
  max_working_set_changes: 500   # qpOASES's
  max_cpu_time_s: 0.035          # wall clock: with the stack's checks and map updates a step stays under 50 ms
  deadline_s: 0.040              # the step never waits longer: a late solve finishes beside it (fallback meanwhile)
  tolerance: 1.0e-8
  mu_strategy: adaptive           # quality-function oracle; bench mpc: ~40 % fewer iterations than monotone
  mu_init: 1.0e-4                # monotone warm starts only
  warm_start: true
  condensed: false               # true: the states eliminated (README: 0.84x at N = 20, 1.36x at N = 40)
  max_consecutive_failures: 3
  stop_decel_mps2: 2.5
  mumps_mem_percent: 10
  mumps_pivot_order: 0            # AMD (measured faster here than 7 = automatic)
