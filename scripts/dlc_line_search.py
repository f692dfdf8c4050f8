#!/usr/bin/env python3
"""Search for the ISO 3888-2 reference line of src/map/generators.cpp
(make_dlc_course): two overlapping quintic smooth steps y1 -> y3 -> y5 of the
rear axle, parameters (y1, y3, y5, start1, length1, start2, length2), chosen to
minimise the peak lateral acceleration at 60 km/h with the van's footprint
`margin` clear of every cone grown by `grow` (its cells in the 0.1 m grid).
Nelder-Mead from a few starts on a penalised objective (numpy only).
Usage: dlc_line_search.py [margin=0.05] [grow=0.04]   (about 5 minutes)
Found (margin 0.05, grow 0.04): y offsets -0.125 / +0.268 / -0.162 from the lane
centres, steps at x 6.386 + 27.386 m and 30.766 + 26.27 m, 8.28 m/s^2 at 60 km/h.
"""
import sys
import numpy as np

W, WHEELBASE, REAR, FRONT = 1.844, 2.472, 1.048, 2.472 + 1.049  # config/evan.yaml
L1, L3, L5 = 1.1 * W + 0.25, W + 1.0, max(1.3 * W + 0.25, 3.0)
RIGHT1, LEFT1 = -L1 / 2, L1 / 2
RIGHT3 = LEFT1 + 1.0
LEFT3 = RIGHT3 + L3
RIGHT5, LEFT5 = RIGHT1, RIGHT1 + L5
CONE_R = 0.15
CONES = []
for xa, xb, edge, side in [(0, 12, RIGHT1, -1), (0, 12, LEFT1, 1), (25.5, 36.5, RIGHT3, -1), (25.5, 36.5, LEFT3, 1),
                           (49, 61, RIGHT5, -1), (49, 61, LEFT5, 1)]:
    for i in range(5):
        CONES.append((xa + (xb - xa) * i / 4, edge + side * CONE_R))
XS = np.arange(-10, 75, 0.05)
V = 60 / 3.6


def line(p):
    y1, y3, y5, a1, l1, a2, l2 = p
    step = lambda a, l: (lambda t: t ** 3 * (10 - 15 * t + 6 * t * t))(np.clip((XS - a) / l, 0, 1))
    return y1 + (y3 - y1) * step(a1, l1) + (y5 - y3) * step(a2, l2)


def evaluate(p, grow):
    y = line(p)
    dy = np.gradient(y, XS)
    k = np.gradient(dy, XS) / (1 + dy ** 2) ** 1.5
    c, s = np.cos(np.arctan(dy)), np.sin(np.arctan(dy))
    clearance = 1e9
    for cx, cy in CONES:  # distance from the cone to the footprint rectangle
        lx, ly = c * (cx - XS) + s * (cy - y), -s * (cx - XS) + c * (cy - y)
        ex = np.maximum(0, np.maximum(-REAR - lx, lx - FRONT))
        ey = np.maximum(0, np.abs(ly) - W / 2)
        clearance = min(clearance, (np.hypot(ex, ey) - CONE_R - grow).min())
    steer_rate = np.max(np.abs(WHEELBASE * np.gradient(k, XS))) * V
    return np.max(np.abs(k)) * V * V, clearance, steer_rate


def nelder_mead(f, x0, steps, iters=400):
    pts = [np.array(x0, float)] + [np.array(x0, float) + np.eye(len(x0))[i] * steps[i] for i in range(len(x0))]
    vals = [f(p) for p in pts]
    for _ in range(iters):
        order = np.argsort(vals)
        pts, vals = [pts[i] for i in order], [vals[i] for i in order]
        c = np.mean(pts[:-1], axis=0)
        xr = c + (c - pts[-1])
        fr = f(xr)
        if fr < vals[0]:
            xe = c + 2 * (c - pts[-1])
            fe = f(xe)
            pts[-1], vals[-1] = (xe, fe) if fe < fr else (xr, fr)
        elif fr < vals[-2]:
            pts[-1], vals[-1] = xr, fr
        else:
            xc = c + 0.5 * (pts[-1] - c)
            fc = f(xc)
            if fc < vals[-1]:
                pts[-1], vals[-1] = xc, fc
            else:
                pts = [pts[0] + 0.5 * (p - pts[0]) for p in pts]
                vals = [f(p) for p in pts]
    i = int(np.argmin(vals))
    return pts[i], vals[i]


def main():
    margin = float(sys.argv[1]) if len(sys.argv) > 1 else 0.05
    grow = float(sys.argv[2]) if len(sys.argv) > 2 else 0.04

    def objective(p):
        a, clearance, rate = evaluate(p, grow)
        return a + 200 * max(0, margin - clearance) + 20 * max(0, rate - 0.5)  # EPS: 0.6 rad/s

    c3, c5 = (RIGHT3 + LEFT3) / 2, (RIGHT5 + LEFT5) / 2
    best = None
    for start in [[-0.2, c3, c5, 4.7, 28.8, 30.5, 26.8], [-0.15, c3, c5 + 0.4, 6, 25.8, 30.4, 22.5]]:
        p, v = nelder_mead(objective, start, [0.1, 0.2, 0.2, 2, 3, 2, 3])
        p, v = nelder_mead(objective, p, [0.03, 0.05, 0.05, 0.5, 0.5, 0.5, 0.5])
        if best is None or v < best[1]:
            best = (p, v)
    p = best[0]
    a, clearance, rate = evaluate(p, grow)
    print("peak %.2f m/s^2 at 60 km/h, clearance %.3f m, steering rate %.2f rad/s" % (a, clearance, rate))
    print("offsets from the lane centres: y1 %+.3f, y3 %+.3f, y5 %+.3f" % (p[0], p[1] - c3, p[2] - c5))
    print("steps: from x %.3f over %.3f m, from x %.3f over %.3f m" % tuple(p[3:]))


if __name__ == "__main__":
    main()
