#!/usr/bin/env python3
"""Independent cross-check of autodrive's MPC with CasADi + Ipopt.

Reads the problems written by `autodrive bench mpc --export-problems DIR`
(the linearised, discretised prediction model along the reference window, the
weights, scales and limits), formulates the same optimisation problem from the
paper's eq. (30)-(31) with CasADi's Opti stack, solves it with CasADi's Ipopt
from a cold start, and compares the optimal cost with autodrive's. Exit code 1
if any cost differs by more than the tolerance (default 1e-6 relative).

Usage: scripts/casadi_crosscheck.py DIR [--tolerance 1e-6] [--repeats 11]
"""
import argparse
import glob
import json
import statistics
import sys
import time

import casadi as ca


def solve(problem, repeats):
    n, nx = problem["n"], problem["nx"]
    ix = problem["index"]
    w, sc, lim = problem["weights"], problem["scales"], problem["limits"]
    opti = ca.Opti()
    U = opti.variable(2, n)   # [delta; pedal %]
    X = opti.variable(nx, n)  # x_1 .. x_N
    S = opti.variable(1, n)   # slack of the soft cross-track bound
    x0 = ca.DM(problem["x0"])
    cost = 0
    for k in range(n):
        st = problem["stages"][k]
        Ad, Bd, cd = ca.DM(st["Ad"]), ca.DM(st["Bd"]), ca.DM(st["cd"])
        x_prev = x0 if k == 0 else X[:, k - 1]
        opti.subject_to(X[:, k] == Ad @ x_prev + Bd @ U[:, k] + cd)
        r = problem["reference"][k]
        # lateral offset from the reference line at the reference point
        nxr, nyr = -ca.sin(r["yaw"]), ca.cos(r["yaw"])
        e_t = nxr * (X[ix["x"], k] - r["x"]) + nyr * (X[ix["y"], k] - r["y"])
        e_psi = X[ix["yaw"], k] - r["yaw_unwrapped"]
        v = X[ix["v"], k]
        delta, pedal = U[0, k], U[1, k]
        delta_prev = problem["steering_prev_rad"] if k == 0 else U[0, k - 1]
        pedal_prev = problem["pedal_prev_pct"] if k == 0 else U[1, k - 1]
        v_delta = r["v"] * delta  # v*delta at the reference speed (see src/control/mpc_qp.cpp)
        terms = [
            (w["w_et"], e_t, sc["cross_track_m"]),
            (w["w_epsi"], e_psi, sc["heading_rad"]),
            (w["w_p"], pedal, sc["pedal_pct"]),
            (w["w_pdot"], pedal - pedal_prev, sc["pedal_step_pct"]),
            (w["w_delta"], delta, sc["steering_rad"]),
            (w["w_ddelta"], delta - delta_prev, sc["steering_step_rad"]),
            (w["w_vdelta"], v_delta, sc["speed_steering_mps_rad"]),
            (w["w_v"], v - r["v"], sc["speed_mps"]),
        ]
        for weight, term, scale in terms:  # eq. (30), dimensionless terms
            cost += weight / 100.0 * (term / scale) ** 2
        cost += lim["slack_weight"] * S[0, k] ** 2 + lim["slack_linear_weight"] * S[0, k]
        # eq. (31): hard input and rate bounds, soft output bound
        opti.subject_to(opti.bounded(-lim["max_steering_rad"], delta, lim["max_steering_rad"]))
        opti.subject_to(opti.bounded(-100.0, pedal, 100.0))
        opti.subject_to(opti.bounded(-lim["max_steering_step_rad"], delta - delta_prev, lim["max_steering_step_rad"]))
        opti.subject_to(opti.bounded(-lim["max_pedal_step_pct"], pedal - pedal_prev, lim["max_pedal_step_pct"]))
        opti.subject_to(S[0, k] >= 0)
        opti.subject_to(e_t <= lim["lane_half_width_m"] + S[0, k])
        opti.subject_to(-e_t <= lim["lane_half_width_m"] + S[0, k])
    opti.minimize(cost)
    # bound_relax_factor 0: CasADi passes the bounds as general constraints; relaxing
    # those (Ipopt's default 1e-8) shifts its optimum by about 1e-5 of the cost.
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes", "tol": 1e-10,
                                                 "bound_relax_factor": 0.0, "linear_solver": "mumps"})
    times, value = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        sol = opti.solve()
        times.append((time.perf_counter() - t0) * 1e3)
        value = float(sol.value(cost))
    return value, statistics.median(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--tolerance", type=float, default=1e-6)
    ap.add_argument("--repeats", type=int, default=11)
    args = ap.parse_args()
    files = sorted(glob.glob(f"{args.dir}/mpc_problem_n*.json"), key=lambda f: int(f.split("_n")[-1][:-5]))
    if not files:
        print(f"no mpc_problem_n*.json in {args.dir}", file=sys.stderr)
        return 2
    ok = True
    print(f"{'N':>4} {'autodrive cost':>16} {'casadi cost':>16} {'rel diff':>10} {'autodrive ms':>13} {'casadi ms':>10} {'ratio':>6}")
    for f in files:
        with open(f) as fh:
            p = json.load(fh)
        ours = p["autodrive"]["cost"]
        theirs, t = solve(p, args.repeats)
        rel = abs(ours - theirs) / max(1.0, abs(theirs))
        ok = ok and rel <= args.tolerance and p["autodrive"]["status"] == "solved"
        ms = p["autodrive"]["solve_ms_median"]
        print(f"{p['n']:>4} {ours:>16.10f} {theirs:>16.10f} {rel:>10.2e} {ms:>13.2f} {t:>10.2f} {t / ms:>6.2f}")
    print("cross-check passed" if ok else "cross-check FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
