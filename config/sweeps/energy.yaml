# The energy study (paper sec. 5.3, Table 2, Figs. 16-17): ten MPC weight sets on
# the route of experiment 2 (route_setting1.yaml's loop at 10 km/h), and the PID
# as the baseline of eq. (33). The paper's Table 2 values are not in its text; the
# sets follow its description: the states (w_et + w_epsi + w_v + w_vdelta, as in
# Table 1's "85 % on the states") between 45 and 55 %, w_v = w_vdelta,
# w_delta + w_ddelta between 20.5 and 24, w_p + w_pdot between 23 and 34.5. Here
# case k (1..10) takes w_p + w_pdot = 23 + 11.5 (k-1)/9 and w_delta + w_ddelta =
# 24 - 3.5 (k-1)/9, the states the rest (53 down to 45); w_v = w_vdelta = 10 and
# each pair split evenly. Each set sums to 100.
# Run: autodrive sweep config/sweeps/energy.yaml --out runs/energy
#      python3 scripts/report_experiments.py energy runs/energy --out runs/energy/report
name: energy
scenarios: [../scenarios/route_setting1.yaml, ../scenarios/route_pid.yaml]
weight_sets:
  - {name: case1, w_et: 16.5, w_epsi: 16.5, w_p: 11.5, w_pdot: 11.5, w_delta: 12, w_ddelta: 12, w_vdelta: 10, w_v: 10}
  - {name: case2, w_et: 16.0556, w_epsi: 16.0556, w_p: 12.1389, w_pdot: 12.1389, w_delta: 11.8056, w_ddelta: 11.8056, w_vdelta: 10, w_v: 10}
  - {name: case3, w_et: 15.6111, w_epsi: 15.6111, w_p: 12.7778, w_pdot: 12.7778, w_delta: 11.6111, w_ddelta: 11.6111, w_vdelta: 10, w_v: 10}
  - {name: case4, w_et: 15.1667, w_epsi: 15.1667, w_p: 13.4167, w_pdot: 13.4167, w_delta: 11.4167, w_ddelta: 11.4167, w_vdelta: 10, w_v: 10}
  - {name: case5, w_et: 14.7222, w_epsi: 14.7222, w_p: 14.0556, w_pdot: 14.0556, w_delta: 11.2222, w_ddelta: 11.2222, w_vdelta: 10, w_v: 10}
  - {name: case6, w_et: 14.2778, w_epsi: 14.2778, w_p: 14.6944, w_pdot: 14.6944, w_delta: 11.0278, w_ddelta: 11.0278, w_vdelta: 10, w_v: 10}
  - {name: case7, w_et: 13.8333, w_epsi: 13.8333, w_p: 15.3333, w_pdot: 15.3333, w_delta: 10.8333, w_ddelta: 10.8333, w_vdelta: 10, w_v: 10}
  - {name: case8, w_et: 13.3889, w_epsi: 13.3889, w_p: 15.9722, w_pdot: 15.9722, w_delta: 10.6389, w_ddelta: 10.6389, w_vdelta: 10, w_v: 10}
  - {name: case9, w_et: 12.9444, w_epsi: 12.9444, w_p: 16.6111, w_pdot: 16.6111, w_delta: 10.4444, w_ddelta: 10.4444, w_vdelta: 10, w_v: 10}
  - {name: case10, w_et: 12.5, w_epsi: 12.5, w_p: 17.25, w_pdot: 17.25, w_delta: 10.25, w_ddelta: 10.25, w_vdelta: 10, w_v: 10}
