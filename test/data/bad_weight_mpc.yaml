# An MPC configuration with a negative weight (test of the nodes' error path).
weights: {w_et: 27.5, w_epsi: 27.5, w_p: 5, w_pdot: 5, w_delta: 2.5, w_ddelta: 2.5, w_vdelta: 10, w_v: -20}
