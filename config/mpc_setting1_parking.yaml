# MPC, Setting 1 (safety) of the seed paper's Table 1 -- the same weights as
# mpc_setting1.yaml -- with scales for parking speeds (<= 2 m/s). With the route
# scales (heading 0.1 rad, speed 1 m/s) the heading term dominates when a
# planner's path switches from full lock one way to the other faster than the
# EPS can follow: the MPC then drives faster than the reference to turn the van
# sooner and leaves the path. Trials on config/scenarios/reverse_parking.yaml
# (autodrive run): heading 0.1 collides at every speed scale; heading 0.3 with
# speed 0.3 or 0.2 parks (0.2: within 0.03 m and 0.15 deg over seeds 1-6);
# heading 0.5 parks but collides in obstacle_replan; cross-track 0.25 collides.
name: mpc_setting1_parking
weights: {w_et: 27.5, w_epsi: 27.5, w_v: 20.0, w_vdelta: 10.0, w_p: 5.0, w_pdot: 5.0, w_delta: 2.5, w_ddelta: 2.5}
scales:
  cross_track_m: 0.35            # closed-loop trials: 1 m sluggish, 0.25 m overshoots, 0.35 m none
  heading_rad: 0.3              # parking trials, see above
  pedal_pct: 100.0
  pedal_step_pct: 10.0
  steering_rad: 0.6              # full lock
  steering_step_rad: 0.06        # EPS rate 0.6 rad/s x 0.1 s
  speed_steering_mps_rad: 1.0
  speed_mps: 0.2                # parking trials, see above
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
