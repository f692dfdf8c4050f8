#!/usr/bin/env python3
"""Whether two sweep tables (sweep.csv) hold the same runs with the same results.

Usage: sweep_tables_equal.py A.csv B.csv [--ignore COL,...]
Rows are matched by name; every column is compared as text except the ignored
ones (default: the wall-clock columns wall_time_s and real_time_factor, and
shard, which says where a run ran). Exit 0 when equal, 1 with the differing
cells listed, 2 on a missing file or a table without a name column.
"""
import argparse
import csv
import sys


def load(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit("sweep_tables_equal: %s: %s" % (path, e.strerror))
    if rows and "name" not in rows[0]:
        sys.exit("sweep_tables_equal: %s: no 'name' column" % path)
    return rows


def main():
    p = argparse.ArgumentParser()
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--ignore", default="wall_time_s,real_time_factor,shard")
    a = p.parse_args()
    ignore = set(x for x in a.ignore.split(",") if x)
    ra, rb = load(a.a), load(a.b)
    diffs = []
    if [r["name"] for r in ra] != [r["name"] for r in rb]:
        diffs.append("runs or their order differ: %d rows vs %d" % (len(ra), len(rb)))
    cols_a = list(ra[0].keys()) if ra else []
    cols_b = list(rb[0].keys()) if rb else []
    if cols_a != cols_b:
        diffs.append("columns differ: %s vs %s" % (cols_a, cols_b))
    by_name = {r["name"]: r for r in rb}
    compared = 0
    for r in ra:
        o = by_name.get(r["name"])
        if o is None:
            continue
        for c in cols_a:
            if c in ignore or c not in o:
                continue
            compared += 1
            if r[c] != o[c]:
                diffs.append("%s: %s: %r vs %r" % (r["name"], c, r[c], o[c]))
    for d in diffs[:40]:
        print("  " + d)
    print("sweep tables %s: %d rows, %d cells compared (ignored: %s)"
          % ("equal" if not diffs else "DIFFER", len(ra), compared, ",".join(sorted(ignore))))
    return 0 if not diffs else 1


if __name__ == "__main__":
    sys.exit(main())
