#!/usr/bin/env python3
"""Checks the output of `autodrive plan --json` as a user of it would.

Usage: check_plan_json.py <autodrive> <plan args...> [--expect-goal x y yaw] [--tpcap-goal FILE] [--png FILE]
Runs the command, then asserts: status solved, the documented fields present,
poses at most 0.2 m apart, the last pose on the goal (within 0.05 m and 1 deg),
collision-free by the CLI's exact check, and the PNG (if asked for) a picture of the map with the path drawn in its colours (apps/plan_png.cpp:
forward moves red, reverse moves blue), made by this run. Each check is explicit
(not an assert, which python -O removes); exit 1 on the first that fails.
"""
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def check(ok, what):
    if not ok:
        sys.exit("check_plan_json: FAIL: " + what)


def main():
    args = sys.argv[1:]
    goal = None
    if "--expect-goal" in args:
        i = args.index("--expect-goal")
        goal = [float(v) for v in args[i + 1:i + 4]]
        del args[i:i + 4]
    if "--tpcap-goal" in args:
        i = args.index("--tpcap-goal")
        with open(args[i + 1]) as f:
            v = [float(x) for x in f.read().replace("\n", ",").split(",") if x.strip()]
        goal = v[3:6]
        del args[i:i + 2]
    png = args[args.index("--png") + 1] if "--png" in args else None
    if png is not None and os.path.exists(png):
        os.remove(png)  # a drawing left by an earlier run must not pass

    out = subprocess.run(args + ["--json"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"exit code {out.returncode}: {out.stderr}{out.stdout[:400]}")
    j = json.loads(out.stdout)
    for key in ("status", "planning_time_ms", "expansions", "path_length_m", "cusps", "min_clearance_m",
                "final_position_error_m", "final_yaw_error_rad", "poses", "collision_free"):
        check(key in j, f"missing field {key}")
    check(j["status"] == "solved", "status " + j["status"])
    check(j["collision_free"], "path collides")
    poses = j["poses"]
    check(len(poses) >= 2, "fewer than two poses")
    for a, b in zip(poses, poses[1:]):
        d = math.hypot(b[0] - a[0], b[1] - a[1])
        check(d <= 0.2 + 1e-6, f"poses {d:.3f} m apart")
        check(a[3] in (1, -1), f"direction {a[3]}")
    cusps = sum(1 for a, b in zip(poses, poses[1:]) if a[3] != b[3])
    check(cusps == j["cusps"], f"{cusps} cusps in the poses, {j['cusps']} reported")
    check(j["final_position_error_m"] <= 0.05 and j["final_yaw_error_rad"] <= math.radians(1),
          f"final error {j['final_position_error_m']} m / {j['final_yaw_error_rad']} rad")
    if goal is not None:
        last = poses[-1]
        dyaw = math.atan2(math.sin(last[2] - goal[2]), math.cos(last[2] - goal[2]))
        err = math.hypot(last[0] - goal[0], last[1] - goal[1])
        check(err <= 0.05 and abs(dyaw) <= math.radians(1), f"last pose {last} vs goal {goal}")
    if png is not None:
        import check_figures  # noqa: PLC0415 (Pillow: only for the drawing)

        forward = sum(1 for p in poses[1:] if p[3] == 1)
        reverse = sum(1 for p in poses[1:] if p[3] == -1)
        colours = []
        if forward:
            colours.append(("forward moves", (210, 30, 30), 20))
        if reverse:
            colours.append(("reverse moves", (30, 60, 200), 20))
        errors = check_figures.check({"file": png, "size": None, "colours": colours})
        check(not errors, "; ".join(errors))
    print(f"ok: {len(poses)} poses, {j['path_length_m']:.2f} m, {j['cusps']} cusps, {j['planning_time_ms']:.2f} ms")


if __name__ == "__main__":
    main()
