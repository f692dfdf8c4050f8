#!/usr/bin/env python3
"""Plots of an `autodrive run` folder, like the paper's figures.

Usage: plot_run.py RUN_DIR LOT_FILE
Writes RUN_DIR/map.png (the lot, the scripted obstacles, the planned paths, the
driven track) and
RUN_DIR/signals.png (steering, yaw rate, pedal and brake, speed, tracking
errors over time, with the emergency stops marked).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    parts, pos = [], 0
    while len(parts) < 4:  # magic, width, height, maxval (comments skipped)
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        parts.append(data[pos:end])
        pos = end
    pos += 1
    w, h = int(parts[1]), int(parts[2])
    if parts[0] != b"P5":
        raise ValueError(f"{path}: only binary PGM (P5) is drawn")
    px = data[pos:pos + w * h]
    return [[px[r * w + c] for c in range(w)] for r in range(h)], w, h


def read_map(lot_file):
    """(image rows top-down, extent) of the lot's map, or None."""
    import yaml  # noqa: PLC0415 (python3-yaml comes with matplotlib's Debian dependencies)

    with open(lot_file) as f:
        lot = yaml.safe_load(f)
    map_yaml = os.path.join(os.path.dirname(lot_file), lot["map"])
    with open(map_yaml) as f:
        m = yaml.safe_load(f)
    img, w, h = read_pgm(os.path.join(os.path.dirname(map_yaml), m["image"]))
    res, ox, oy = float(m["resolution"]), float(m["origin"][0]), float(m["origin"][1])
    return img, (ox, ox + w * res, oy, oy + h * res)


def main():
    run_dir, lot_file = sys.argv[1], sys.argv[2]
    with open(os.path.join(run_dir, "run.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    plans = {}
    with open(os.path.join(run_dir, "paths.csv")) as f:
        for r in csv.DictReader(f):
            plans.setdefault(int(r["plan"]), []).append((float(r["x"]), float(r["y"]), int(r["direction"])))
    col = {k: [float(r[k]) for r in rows] for k in rows[0] if k not in ("mode", "controller_status")}
    t = col["t"]

    fig, ax = plt.subplots(figsize=(10, 7))
    try:
        img, extent = read_map(lot_file)
        ax.imshow(img, cmap="gray", vmin=0, vmax=255, extent=extent, origin="upper")
    except Exception as e:  # the map is context only; the track is still drawn
        print(f"plot_run: map not drawn: {e}", file=sys.stderr)
    obstacles = {}
    obstacles_csv = os.path.join(run_dir, "obstacles.csv")
    if os.path.exists(obstacles_csv):
        with open(obstacles_csv) as f:
            for r in csv.DictReader(f):
                obstacles.setdefault(r["id"], []).append((float(r["x"]), float(r["y"])))
    for i, (name, verts) in enumerate(sorted(obstacles.items())):
        ax.fill([v[0] for v in verts], [v[1] for v in verts], color="orange", alpha=0.8,
                label="scripted obstacle" if i == 0 else None)
    for k, pts in sorted(plans.items()):
        # Above the driven track, which follows it within centimetres.
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "--", lw=1.2, zorder=4,
                label="planned path" if k == 0 else f"re-planned path {k}")
    ax.plot(col["x"], col["y"], "r-", lw=2.5, zorder=3, label="driven (rear axle)")
    ax.plot(col["x"][0], col["y"][0], "go", label="start")
    ax.plot(col["x"][-1], col["y"][-1], "ks", label="end")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{summary['scenario']}: {summary['end_reason']}, final error "
                 f"{summary['final_position_error_m']:.3f} m")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "map.png"), dpi=110)
    plt.close(fig)

    stops = [e["t"] for e in summary["events"] if e["type"] == "emergency_stop"]
    fig, axes = plt.subplots(5, 1, figsize=(10, 11), sharex=True)
    series = [
        ([("steering_rad", "actual"), ("steering_cmd_rad", "command")], "steering [rad]"),
        ([("yaw_rate_radps", "yaw rate")], "yaw rate [rad/s]"),
        ([("pedal_pct", "accelerator"), ("brake_pct", "brake")], "pedal [%]"),
        ([("v", "speed"), ("ref_v", "reference")], "speed [m/s]"),
        ([("cross_track_m", "cross-track [m]"), ("heading_error_rad", "heading [rad]")], "tracking error"),
    ]
    for a, (lines, label) in zip(axes, series):
        for key, name in lines:
            a.plot(t, col[key], label=name, lw=1.2)
        for s in stops:
            a.axvline(s, color="r", ls=":", lw=1)
        a.set_ylabel(label)
        a.grid(True, alpha=0.3)
        a.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "signals.png"), dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main()
