#!/usr/bin/env python3
"""Reports of the paper's experiments from autodrive run folders, and the checks
of their claims (used by ctest with --check).

  report_experiments.py route RUN_SETTING1 RUN_SETTING2 --out DIR [--check]
      Figs. 11-13: Setting 1 has the lower RMS and max cross-track error and the
      lower RMS speed error; Setting 2 the lower peak lateral acceleration and jerk.
  report_experiments.py dlc RUN_MPC RUN_PID --out DIR [--check] [--max-ratio 0.7]
      Figs. 14-15: the MPC finishes the course without touching a cone, and its
      peak cross-track error is at most max-ratio times the PID's.
  report_experiments.py energy SWEEP_DIR --out DIR [--check] [--min-spearman 0.8]
      Table 2, Figs. 16-17: energy by eq. (32) per weight set, the improvement over
      the PID by eq. (33), and its Spearman rank correlation with w_p + w_pdot.
  report_experiments.py sweep SWEEP_DIR --name NAME --out DIR [--check] [--min-success 0.9]
      A robustness sweep (the integral test over seeds, every space of the lot):
      the success rate (parked, no collision) and the spread of the KPIs.

  report_experiments.py index --out DIR [--page NAME ...] [--run NAME=RUN_DIR ...]
      The index of the report: each page with its claims passed and failed and a
      link to each of its figures, each run with its outcome and its plots; a
      figure that is not there is named as missing.

Each writes DIR/<experiment>.md (a KPI table, the claims with PASS/FAIL, and its
figures; where a figure could not be made, the page says so and why). Exit code
1 when --check and a claim fails, or --require-figures and a figure is missing.
Only the standard library is needed for the checks; the figures need matplotlib
(the project's Python: scripts/python.sh).
"""
import argparse
import csv
import json
import os
import sys


def load_run(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(folder, "run.csv")) as f:
        rows = list(csv.DictReader(f))
    return summary, rows


def column(rows, key, only_tracking=True):
    out_t, out_v = [], []
    for r in rows:
        if only_tracking and r.get("controller_status", "-") == "-":
            continue
        out_t.append(float(r["t"]))
        out_v.append(float(r[key]))
    return out_t, out_v


def pyplot():
    """(pyplot, None), or (None, why not) when matplotlib cannot be imported."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        return plt, None
    except ImportError as e:
        return None, ("%s cannot import matplotlib (%s); run scripts/setup.sh, or set AUTODRIVE_PYTHON "
                      "to a Python 3 with matplotlib" % (sys.executable, e))


class Figures:
    """The figures of one page. Each is drawn when matplotlib is there; one that
    cannot be made is kept with the reason, which the page shows in its place."""

    def __init__(self, out):
        self.out, self.made, self.missing = out, [], []
        self.plt, self.reason = pyplot()

    def draw(self, name, caption, fn):
        """fn(plt, path) draws the figure into path."""
        if self.plt is None:
            self.missing.append((name, caption, self.reason))
            return
        try:
            fn(self.plt, os.path.join(self.out, name))
            self.made.append((name, caption))
        except Exception as e:  # noqa: BLE001 (the page says what went wrong, the claims still count)
            self.missing.append((name, caption, "%s: %s" % (type(e).__name__, e)))


def overlay(plt, path, runs, panels, title):
    """runs: [(label, rows)], panels: [(column, y label)]."""
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.4 * len(panels)), sharex=True)
    if len(panels) == 1:
        axes = [axes]
    for ax, (key, ylabel) in zip(axes, panels):
        for label, rows in runs:
            t, v = column(rows, key)
            ax.plot(t, v, label=label, linewidth=1.0)
        if key == "v":
            t, v = column(runs[0][1], "ref_v")
            ax.plot(t, v, "k--", linewidth=0.8, label="reference")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[0].set_title(title)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_page(out_dir, name, title, intro, table, claims, figures):
    """figures: a Figures."""
    os.makedirs(out_dir, exist_ok=True)
    lines = ["# " + title, "", intro, ""]
    if table:
        header, body = table
        lines.append("| " + " | ".join(header) + " |")
        lines.append("|" + "---|" * len(header))
        for row in body:
            lines.append("| " + " | ".join(row) + " |")
        lines.append("")
    lines.append("## Claims")
    lines.append("")
    for text, ok in claims:
        lines.append("- **%s** %s" % ("PASS" if ok else "FAIL", text))
    lines.append("")
    for fig, caption in figures.made:
        lines.append("![%s](%s)" % (caption, fig))
        lines.append("")
    for fig, caption, why in figures.missing:
        lines.append("*Figure `%s` (%s) is missing: %s.*" % (fig, caption, why))
        lines.append("")
    path = os.path.join(out_dir, name + ".md")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    return path


def finish(claims, a, page, figures):
    for text, ok in claims:
        print("%s %s" % ("PASS" if ok else "FAIL", text))
    reasons = sorted(set(why for _, _, why in figures.missing))
    for why in reasons:
        names = ", ".join(f for f, _, w in figures.missing if w == why)
        print("report_experiments.py: figures not made (%s): %s" % (names, why), file=sys.stderr)
    print("report: " + page)
    if a.check and not all(ok for _, ok in claims):
        return 1
    if a.require_figures and figures.missing:
        return 1
    return 0


def load_extras(a):
    """--extra LABEL=RUN_DIR: further controllers shown beside the compared two (no claims)."""
    out = []
    for e in a.extra:
        label, _, folder = e.partition("=")
        if not folder:
            raise ValueError("--extra expects LABEL=RUN_DIR, got '%s'" % e)
        s, r = load_run(folder)
        out.append((label, s, r))
    return out


def cmd_route(a):
    (s1, r1), (s2, r2) = load_run(a.setting1), load_run(a.setting2)
    extras = load_extras(a)
    keys = [
        ("rms_cross_track_m", "RMS cross-track [m]", "%.4f"),
        ("max_cross_track_m", "max cross-track [m]", "%.4f"),
        ("rms_speed_error_mps", "RMS speed error [m/s]", "%.3f"),
        ("max_lat_accel_mps2", "peak lateral acceleration [m/s^2]", "%.2f"),
        ("max_lat_jerk_mps3", "peak lateral jerk [m/s^3]", "%.2f"),
        ("energy_wh", "battery energy [Wh]", "%.2f"),
        ("end_reason", "end", "%s"),
    ]
    body = [[label, fmt % s1[k], fmt % s2[k]] + [fmt % es[k] for _, es, _ in extras] for k, label, fmt in keys]
    # The paper's claims are orderings (Figs. 11-13 compare two curves); the
    # test asserts the orderings, strictly, on the true (not estimated) pose.
    claims = [
        ("both settings finish the lap without a collision",
         s1["end_reason"] == "finished" and s2["end_reason"] == "finished" and s1["collisions"] == 0
         and s2["collisions"] == 0),
        ("Setting 1 has the lower RMS cross-track error (%.4f < %.4f m)" % (s1["rms_cross_track_m"],
                                                                           s2["rms_cross_track_m"]),
         s1["rms_cross_track_m"] < s2["rms_cross_track_m"]),
        ("Setting 1 has the lower max cross-track error (%.4f < %.4f m)" % (s1["max_cross_track_m"],
                                                                           s2["max_cross_track_m"]),
         s1["max_cross_track_m"] < s2["max_cross_track_m"]),
        ("Setting 1 follows the reference speed better (RMS %.3f < %.3f m/s)" % (s1["rms_speed_error_mps"],
                                                                                s2["rms_speed_error_mps"]),
         s1["rms_speed_error_mps"] < s2["rms_speed_error_mps"]),
        ("Setting 2 has the lower peak lateral acceleration (%.2f < %.2f m/s^2)" % (s2["max_lat_accel_mps2"],
                                                                                   s1["max_lat_accel_mps2"]),
         s2["max_lat_accel_mps2"] < s1["max_lat_accel_mps2"]),
        ("Setting 2 has the lower peak lateral jerk (%.2f < %.2f m/s^3)" % (s2["max_lat_jerk_mps3"],
                                                                           s1["max_lat_jerk_mps3"]),
         s2["max_lat_jerk_mps3"] < s1["max_lat_jerk_mps3"]),
    ]
    figures = Figures(a.out)
    runs = [("Setting 1", r1), ("Setting 2", r2)] + [(l, er) for l, _, er in extras]
    for name, key, ylabel, title in [
        ("route_cross_track.png", "cross_track_m", "cross-track [m]", "Fig. 11: tracking"),
        ("route_speed.png", "v", "speed [m/s]", "Fig. 12: speed"),
        ("route_lat_accel.png", "lat_accel_mps2", "lateral acc. [m/s^2]", "Fig. 13: lateral acceleration"),
    ]:
        figures.draw(name, title, lambda plt, path, key=key, ylabel=ylabel, title=title:
                     overlay(plt, path, runs, [(key, ylabel)], title))
    page = write_page(a.out, "route", "Route tracking, Setting 1 vs Setting 2 (paper sec. 5.1)",
                      "Runs: `%s`, `%s`." % (a.setting1, a.setting2),
                      (["KPI", "Setting 1", "Setting 2"] + [l for l, _, _ in extras], body), claims, figures)
    return finish(claims, a, page, figures)


def cmd_dlc(a):
    (sm, rm), (sp, rp) = load_run(a.mpc), load_run(a.pid)
    extras = load_extras(a)
    keys = [
        ("end_reason", "end", "%s"),
        ("max_cross_track_m", "max cross-track [m]", "%.3f"),
        ("rms_cross_track_m", "RMS cross-track [m]", "%.3f"),
        ("max_lat_accel_mps2", "peak lateral acceleration [m/s^2]", "%.2f"),
        ("min_clearance_m", "min clearance to a cone [m]", "%.3f"),
    ]
    body = [[label, fmt % sm[k], fmt % sp[k]] + [fmt % es[k] for _, es, _ in extras] for k, label, fmt in keys]
    # 0.7: the bound. A PID run that ends at a cone has its peak error
    # up to that point only, which makes the ratio harder, not easier, to meet.
    ratio = sm["max_cross_track_m"] / max(1e-9, sp["max_cross_track_m"])
    if a.beyond_grip:
        # The course at this speed needs more lateral acceleration than the
        # tyres give: what must hold is that no controller gets through.
        everyone = [("MPC", sm), ("PID", sp)] + [(l, es) for l, es, _ in extras]
        claims = [("beyond the tyres' grip every controller leaves its lane and touches a cone (%s)" %
                   ", ".join("%s: %s" % (l, x["end_reason"]) for l, x in everyone),
                   all(x["end_reason"] == "collision" for _, x in everyone))]
    else:
        claims = [
            ("the MPC finishes the course without touching a cone (end: %s)" % sm["end_reason"],
             sm["end_reason"] == "finished" and sm["collisions"] == 0),
            ("the MPC's peak cross-track error is at most %.2f x the PID's (%.3f / %.3f = %.2f)" %
             (a.max_ratio, sm["max_cross_track_m"], sp["max_cross_track_m"], ratio), ratio <= a.max_ratio),
        ]
    figures = Figures(a.out)
    runs = [("MPC", rm), ("PID", rp)] + [(l, er) for l, _, er in extras]
    figures.draw(a.name + "_histories.png", "Figs. 14-15: double lane change",
                 lambda plt, path: overlay(plt, path, runs,
                                           [("cross_track_m", "cross-track [m]"), ("yaw_rate_radps", "yaw rate [rad/s]"),
                                            ("lat_accel_mps2", "lateral acc. [m/s^2]")],
                                           "Figs. 14-15: double lane change"))
    speed = "".join(c for c in a.name if c.isdigit())  # dlc_60 -> 60
    title = "ISO 3888-2 double lane change%s, MPC vs PID (paper sec. 5.2)" % (" at %s km/h" % speed if speed else "")
    page = write_page(a.out, a.name, title,
                      "Runs: `%s`, `%s`." % (a.mpc, a.pid), (["KPI", "MPC", "PID"] + [l for l, _, _ in extras], body),
                      claims, figures)
    return finish(claims, a, page, figures)


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = 0.5 * (i + j) + 1.0  # ties share the mean rank
        i = j + 1
    return r


def spearman(x, y):
    rx, ry = ranks(x), ranks(y)
    mx, my = sum(rx) / len(rx), sum(ry) / len(ry)
    num = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    den = (sum((a - mx) ** 2 for a in rx) * sum((b - my) ** 2 for b in ry)) ** 0.5
    return num / den if den > 0 else 0.0


def cmd_energy(a):
    with open(os.path.join(a.sweep, "sweep.csv")) as f:
        rows = list(csv.DictReader(f))
    pid = [r for r in rows if not r["weight_set"]]
    mpc = [r for r in rows if r["weight_set"]]
    if len(pid) != 1 or len(mpc) < 3:
        print("expected one PID run and at least 3 weight sets in %s/sweep.csv" % a.sweep, file=sys.stderr)
        return 2
    e_pid = float(pid[0]["energy_pedal_q"])
    wh_pid = float(pid[0]["energy_wh"])
    pedal, improvement, body = [], [], []
    for r in mpc:
        e = float(r["energy_pedal_q"])
        imp = 100.0 * (e_pid - e) / e_pid  # eq. (33)
        pedal.append(float(r["w_p"]) + float(r["w_pdot"]))
        improvement.append(imp)
        body.append([r["weight_set"], "%.2f" % pedal[-1], "%.2f" % (float(r["w_delta"]) + float(r["w_ddelta"])),
                     "%.4f" % e, "%.3f" % imp, "%.2f" % float(r["energy_wh"]), "%.4f" % float(r["rms_cross_track_m"]),
                     r["end_reason"]])
    body.append(["PID", "-", "-", "%.4f" % e_pid, "0", "%.2f" % wh_pid, "%.4f" % float(pid[0]["rms_cross_track_m"]),
                 pid[0]["end_reason"]])
    rho = spearman(pedal, improvement)
    all_done = all(r["end_reason"] == "finished" for r in rows)
    claims = [
        ("every run finishes the lap", all_done),
        ("the improvement over the PID rises with w_p + w_pdot: Spearman %.3f >= %.2f" % (rho, a.min_spearman),
         rho >= a.min_spearman),
    ]
    def draw(plt, path):
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(pedal, improvement, "o-")
        for x, y, r in zip(pedal, improvement, mpc):
            ax.annotate(r["weight_set"], (x, y), fontsize=7, textcoords="offset points", xytext=(3, 3))
        ax.set_xlabel("w_p + w_pdot [%]")
        ax.set_ylabel("improvement over PID, eq. (33) [%]")
        ax.set_title("Fig. 17: energy improvement vs pedal weights (Spearman %.2f)" % rho)
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)

    figures = Figures(a.out)
    figures.draw("energy_improvement.png", "Fig. 17: energy improvement vs pedal weights", draw)
    page = write_page(
        a.out, "energy", "Energy study (paper sec. 5.3, Table 2, eqs. 32-33)",
        "Sweep: `%s`. E = Q/3600 sum p(k) over the accelerator samples at 10 Hz (eq. 32, in units of Q); "
        "improvement = (E_PID - E) / E_PID (eq. 33); battery energy from the powertrain model." % a.sweep,
        (["set", "w_p + w_pdot", "w_delta + w_ddelta", "E [Q]", "improvement [%]", "battery [Wh]",
          "RMS cross-track [m]", "end"], body), claims, figures)
    return finish(claims, a, page, figures)


def quantile(values, q):
    v = sorted(values)
    if not v:
        return float("nan")
    pos = q * (len(v) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (pos - lo)


def cmd_sweep(a):
    with open(os.path.join(a.sweep, "sweep.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print("no runs in %s/sweep.csv" % a.sweep, file=sys.stderr)
        return 2
    ok = [r for r in rows if r["parked"] == "true" and r["collisions"] == "0"]
    rate = len(ok) / len(rows)
    reasons = {}
    for r in rows:
        reasons[r["end_reason"] or "?"] = reasons.get(r["end_reason"] or "?", 0) + 1
    kpis = [("final_position_error_m", "final position error [m]"), ("final_yaw_error_rad", "final yaw error [rad]"),
            ("max_cross_track_m", "max cross-track [m]"), ("min_clearance_m", "min clearance [m]"),
            ("emergency_stops", "emergency stops"), ("replans", "re-plans"), ("sim_time_s", "simulated time [s]"),
            ("real_time_factor", "real-time factor")]
    body = []
    for key, label in kpis:
        vals = [float(r[key]) for r in ok if r.get(key, "") not in ("", "null")]
        if vals:
            body.append([label, "%.3f" % min(vals), "%.3f" % quantile(vals, 0.5), "%.3f" % quantile(vals, 0.95),
                         "%.3f" % max(vals)])
    failures = ["%s (%s)" % (r["name"], r["end_reason"]) for r in rows if r not in ok]
    claims = [("success rate (parked, no collision) %.1f %% (%d of %d) >= %.0f %%" %
               (100.0 * rate, len(ok), len(rows), 100.0 * a.min_success), rate >= a.min_success)]
    def draw(plt, path):
        if not ok:
            raise ValueError("no successful run to show")
        fig, axes = plt.subplots(1, 3, figsize=(12, 3.2))
        for ax, (key, label) in zip(axes, [kpis[0], kpis[2], kpis[3]]):
            ax.hist([float(r[key]) for r in ok], bins=15)
            ax.set_xlabel(label)
            ax.grid(True, alpha=0.3)
        axes[0].set_ylabel("runs")
        fig.suptitle("%s: %d of %d runs succeeded" % (a.name, len(ok), len(rows)))
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)

    figures = Figures(a.out)
    figures.draw(a.name + "_kpis.png", "KPI spread of the successful runs", draw)
    intro = ("Sweep: `%s`, %d runs. End reasons: %s. KPI spread over the successful runs (min, median, "
             "95th percentile, max).%s" % (a.sweep, len(rows), ", ".join("%s %d" % kv for kv in sorted(reasons.items())),
                                           ("\n\nNot successful: " + ", ".join(failures)) if failures else ""))
    page = write_page(a.out, a.name, a.title or a.name, intro,
                      (["KPI", "min", "median", "p95", "max"], body), claims, figures)
    return finish(claims, a, page, figures)


RUN_PLOTS = [("map.png", "the lot, the planned paths and the driven track"),
             ("signals.png", "steering, yaw rate, pedals, speed and tracking errors over time")]


def cmd_index(a):
    """The report's index: every page and run, each figure linked or named missing."""
    lines = ["# " + a.title, ""]
    missing = 0
    for name in a.page:
        path = os.path.join(a.out, name + ".md")
        if not os.path.exists(path):
            lines.append("- %s: **page missing** (its experiment did not run or failed before its report)" % name)
            missing += 1
            continue
        with open(path) as f:
            text = f.read()
        title = text.splitlines()[0].lstrip("# ").strip() if text else name
        passed, failed = text.count("\n- **PASS**"), text.count("\n- **FAIL**")
        lines.append("- [%s](%s.md): %s; %d claims pass, %d fail" % (name, name, title, passed, failed))
        for line in text.splitlines():
            if line.startswith("!["):
                caption, fig = line[2:].split("](", 1)
                fig = fig.rstrip(")")
                if os.path.exists(os.path.join(a.out, fig)):
                    lines.append("  - figure: [%s](%s)" % (caption, fig))
                else:
                    lines.append("  - figure %s: **missing** (the page links it, the file is not there)" % fig)
                    missing += 1
            elif line.startswith("*Figure `"):
                lines.append("  - " + line.strip("*"))
                missing += 1
    for spec in a.run:
        name, _, folder = spec.partition("=")
        rel = os.path.relpath(folder, a.out)
        try:
            with open(os.path.join(folder, "summary.json")) as f:
                s = json.load(f)
            outcome = "%s, final error %.3f m" % (s["end_reason"], s["final_position_error_m"])
        except (OSError, ValueError, KeyError) as e:
            outcome = "**no summary** (%s)" % e
        lines.append("- run %s: %s ([folder](%s/))" % (name, outcome, rel))
        for fig, caption in RUN_PLOTS:
            if os.path.exists(os.path.join(folder, fig)):
                lines.append("  - [%s](%s/%s): %s" % (fig, rel, fig, caption))
            else:
                lines.append("  - %s: **missing** (the run was made without plots, or they failed: see its log)" % fig)
                missing += 1
    lines.append("")
    path = os.path.join(a.out, "index.md")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    print("report: %s (%d figures missing)" % (path, missing))
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("route")
    r.add_argument("setting1")
    r.add_argument("setting2")
    d = sub.add_parser("dlc")
    d.add_argument("mpc")
    d.add_argument("pid")
    d.add_argument("--max-ratio", type=float, default=0.7)
    d.add_argument("--name", default="dlc", help="page name (dlc_40, dlc_60, ...)")
    d.add_argument("--beyond-grip", action="store_true",
                   help="the speed needs more lateral acceleration than the tyres give: claim that every run hits")
    e = sub.add_parser("energy")
    e.add_argument("sweep")
    e.add_argument("--min-spearman", type=float, default=0.8)
    w = sub.add_parser("sweep")
    w.add_argument("sweep")
    w.add_argument("--name", required=True, help="page name")
    w.add_argument("--title", default="")
    w.add_argument("--min-success", type=float, default=0.9)
    for s in (r, d):
        s.add_argument("--extra", action="append", default=[], metavar="LABEL=RUN_DIR",
                       help="another controller's run, shown in the table and figures (no claim)")
    for s in (r, d, e, w):
        s.add_argument("--out", required=True)
        s.add_argument("--check", action="store_true")
        s.add_argument("--require-figures", action="store_true", help="exit 1 when a figure could not be made")
    i = sub.add_parser("index")
    i.add_argument("--out", required=True)
    i.add_argument("--title", default="autodrive experiments")
    i.add_argument("--page", action="append", default=[], metavar="NAME", help="a page DIR/NAME.md")
    i.add_argument("--run", action="append", default=[], metavar="NAME=RUN_DIR", help="a run folder")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    try:
        return {"route": cmd_route, "dlc": cmd_dlc, "energy": cmd_energy, "sweep": cmd_sweep,
                "index": cmd_index}[a.cmd](a)
    except (OSError, KeyError, ValueError) as err:
        print("report_experiments.py: %s: %s" % (a.cmd, err), file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
