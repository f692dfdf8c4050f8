#!/usr/bin/env python3
"""Checks that an RViz still shows what the recorder must show: the map (free
cells white, occupied cells black) and the planned path (red, ros/rviz/autodrive.rviz's
colour). Counts pixels by colour; exit 1 when one is below its minimum.
Usage: check_still.py STILL.png [--min-path 300] [--min-free 100000] [--min-occupied 20000]
"""
import argparse
import sys

import matplotlib.image as mpimg


def main():
    p = argparse.ArgumentParser()
    p.add_argument("still")
    p.add_argument("--min-path", type=int, default=300)
    p.add_argument("--min-free", type=int, default=100000)
    p.add_argument("--min-occupied", type=int, default=20000)
    a = p.parse_args()
    img = mpimg.imread(a.still)
    if img.dtype != "uint8":
        img = (img[:, :, :3] * 255).round().astype("uint8")
    r, g, b = (img[:, :, i].astype(int) for i in range(3))
    counts = {
        "path (red)": int(((r > 200) & (g < 60) & (b < 60)).sum()),
        "free map cells (white)": int(((r > 245) & (g > 245) & (b > 245)).sum()),
        "occupied map cells (black)": int(((r < 15) & (g < 15) & (b < 15)).sum()),
    }
    minima = {"path (red)": a.min_path, "free map cells (white)": a.min_free,
              "occupied map cells (black)": a.min_occupied}
    ok = True
    for k, n in counts.items():
        good = n >= minima[k]
        ok = ok and good
        print("%s %s: %d pixels (min %d)" % ("ok  " if good else "FAIL", k, n, minima[k]))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
