#!/usr/bin/env python3
"""Checks an `autodrive run` folder beyond the scenario's own KPI checks.

Usage: check_run.py RUN_DIR [--parked] [--max-step-ms MS] [--figures]

  --parked          the run ended parked (within the scenario's tolerance) and
                    without a collision
  --max-step-ms MS  no control step took longer than MS of wall time
                    (summary.json step_time_ms.max; the stack's period is the
                    scenario's control_dt_s, 100 ms for every shipped one)
  --figures         map.png (1100x770: the map, the planned path in matplotlib's
                    first colour, the driven track in red) and signals.png
                    (1000x1100: five panels of lines in the first two colours)
                    are there, decode, and are drawn (test/cli/check_figures.py)
Exit 1 on any failure, each printed with what is wrong.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_figures  # noqa: E402

# scripts/plot_run.py draws the planned path with matplotlib's first colour
# (C0) and the driven rear axle in "r"; signals.png's panels use C0 and C1.
C0, C1, RED = (0x1F, 0x77, 0xB4), (0xFF, 0x7F, 0x0E), (0xFF, 0x00, 0x00)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("run_dir")
    p.add_argument("--parked", action="store_true")
    p.add_argument("--max-step-ms", type=float)
    p.add_argument("--figures", action="store_true")
    a = p.parse_args()
    errors = []
    with open(os.path.join(a.run_dir, "summary.json")) as f:
        s = json.load(f)
    print("%s: %s; control step max %.1f ms, p99 %.1f ms; MPC solve max %.1f ms" %
          (s["scenario"], s["end_reason"], s["step_time_ms"]["max"], s["step_time_ms"]["p99"],
           s["solve_time_ms"]["max"]))
    if a.parked and not (s["parked"] and s["end_reason"] == "parked"):
        errors.append("not parked: the run ended '%s', %.3f m from the goal" %
                      (s["end_reason"], s["final_position_error_m"]))
    if s["collisions"] != 0:
        errors.append("%d collisions" % s["collisions"])
    if a.max_step_ms is not None and s["step_time_ms"]["max"] > a.max_step_ms:
        errors.append("a control step took %.1f ms, over the %.0f ms allowed" % (s["step_time_ms"]["max"], a.max_step_ms))
    if a.figures:
        figs = [
            {"file": os.path.join(a.run_dir, "map.png"), "size": (1100, 770),
             "colours": [("planned path", C0, 150), ("driven track", RED, 300)]},
            {"file": os.path.join(a.run_dir, "signals.png"), "size": (1000, 1100),
             "colours": [("first series", C0, 1000), ("second series", C1, 500)]},
        ]
        for fig in figs:
            errors += check_figures.check(fig)
    for e in errors:
        print("FAIL " + e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
