#!/usr/bin/env python3
"""Checks the output of `autodrive plan --json` as a user of it would.

Usage: check_plan_json.py <autodrive> <plan args...> [--expect-goal x y yaw] [--tpcap-goal FILE] [--png FILE]
Runs the command, then asserts: status solved, the documented fields present,
poses at most 0.2 m apart, the last pose on the goal (within 0.05 m and 1 deg),
collision-free, and the PNG (if asked for) a real PNG.
"""
import json
import math
import subprocess
import sys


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

    out = subprocess.run(args + ["--json"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"exit code {out.returncode}: {out.stderr}{out.stdout[:400]}")
    j = json.loads(out.stdout)
    for key in ("status", "planning_time_ms", "expansions", "path_length_m", "cusps", "min_clearance_m",
                "final_position_error_m", "final_yaw_error_rad", "poses"):
        assert key in j, f"missing field {key}"
    assert j["status"] == "solved", j["status"]
    assert j["collision_free"], "path collides"
    poses = j["poses"]
    assert len(poses) >= 2
    for a, b in zip(poses, poses[1:]):
        d = math.hypot(b[0] - a[0], b[1] - a[1])
        assert d <= 0.2 + 1e-6, f"poses {d:.3f} m apart"
        assert a[3] in (1, -1)
    cusps = sum(1 for a, b in zip(poses, poses[1:]) if a[3] != b[3])
    assert cusps == j["cusps"], (cusps, j["cusps"])
    assert j["final_position_error_m"] <= 0.05 and j["final_yaw_error_rad"] <= math.radians(1)
    if goal is not None:
        last = poses[-1]
        dyaw = math.atan2(math.sin(last[2] - goal[2]), math.cos(last[2] - goal[2]))
        err = math.hypot(last[0] - goal[0], last[1] - goal[1])
        assert err <= 0.05 and abs(dyaw) <= math.radians(1), f"last pose {last} vs goal {goal}"
    if png is not None:
        with open(png, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", "not a PNG"
    print(f"ok: {len(poses)} poses, {j['path_length_m']:.2f} m, {j['cusps']} cusps, {j['planning_time_ms']:.2f} ms")


if __name__ == "__main__":
    main()
