# Hybrid A* planner (autodrive::planning::PlannerConfig). Every field is
# optional; the built-in defaults differ in steering_reserve (0), max_time_ms
# (1000), max_expansions (500000) and the steering costs (0.1, 0.25). The vehicle's wheelbase and steering lock
# come from the vehicle file when the CLI plans (they override these two).
name: planner_default
description: "Lot planning at the map's 0.5 m cells, 72 headings, the paper's six primitives"
wheelbase_m: 2.472
max_steering_rad: 0.60
steering_reserve: 0.1     # paths use at most 90 % of the lock; the rest is the controller's (default 0)
xy_resolution_m: 0.0      # 0 = the map's resolution (0.25 m without a map)
heading_bins: 72          # 5 degrees
steering_samples: 3       # full left, straight, full right (odd, 3..15)
# Re-plans (the stack's, from where the van was stopped) also steer half lock left
# and right within 6 m of their start: stopped 2.6 m before the
# integral test's box, from 25 poses within 0.3 m / 0.15 rad of the stop, the
# three arcs alone found 13 paths with 3-4 cusps (up to 37.8 m, 18,847 expansions,
# one only with the thin margin); with these, all 25 pass the box in the aisle
# with at most 2 cusps (22.8-23.4 m, at most 1,961 expansions). Test
# KeepOut.StoppedBeforeTheIntegralTestsBoxTheVanSwervesPastItInTheAisle.
start_steering_samples: 5
start_fine_radius_m: 6.0
step_length_m: 0.0        # 0 = sqrt(2) x cell size
path_spacing_m: 0.1       # output spacing; every output pose is collision-checked (<= 0.2)
allow_reverse: true
# Costs, compared on config/sweeps/parking_all_spaces.yaml (44 free spaces x
# forward/reverse with the MPC, all with the same controller of the time, a
# variant later dropped): steering 0.1 / change 0.25 (the built-in defaults) park
# 53 of 88 runs -- the search wanders in S-bends that no controller follows within
# the margin; 1.0 / 2.0 park 72; 0.5 / 1.0 with clearance_factor 1 park 70; 1.0 /
# 2.0 with clearance_factor 1 park 70. With today's controller and runner: 87 of 88.
costs:                    # unit: metres of forward driving
  reverse_factor: 1.5     # per metre reversing
  gear_switch_m: 4.0      # per cusp
  steering_factor: 1.0    # extra per metre at full lock
  steering_change_m: 2.0  # per full-left-to-full-right change
  clearance_factor: 0.0   # extra per metre when clearance < clearance_ref_m (0 = off)
  clearance_ref_m: 1.0
heuristic_weight: 2.0     # weighted A*; vs 1.0 on the lot: paths +2.1 % (median), 8.5x faster (median)
shot_distance_m: 5.0      # Reeds-Shepp shot every 1 + floor(h / this) expansions
rs_table_radius_m: 16.0   # Reeds-Shepp heuristic tabulated within this distance of the goal
free_space_margin_m: 6.0  # without a map: lattice = obstacles, start, goals + this
max_time_ms: 30000.0    # a safety net: the expansion budget below ends a search, so that runs repeat exactly
max_expansions: 100000  # about 2.5 s here; lot queries need 100-10,000, a narrow re-plan up to 60,000
record_tree: false
smooth: true              # splines per segment, re-checked for collision and curvature
smooth_waypoint_spacing_m: 2.0
escape_trigger_m: 0.5     # a goal from which no straight or full-lock move gets this far (a tight slot) gets pull-out manoeuvres (0 = off)
