#!/usr/bin/env python3
"""autodrive sweep: shards into one folder, a stopped sweep resumed, one table.

Usage: check_sweep_resume.py AUTODRIVE SWEEP_FILE WORKDIR [--mpc-time-cap S]

1. The sweep on one machine (--jobs 2) into WORKDIR/local.
2. Shard 2/2 into WORKDIR/shards: its run is done, the table lists the other
   run with no exit code; then shard 1/2 into the same folder: the table is
   complete and equal to the local one (scripts/sweep_tables_equal.py: every
   column but the wall-clock times and the shard), each row naming its shard.
3. A sweep (--jobs 1) into WORKDIR/stopped is sent SIGTERM while its second
   run drives, after the first has finished: it exits 130 with one run left
   undone and no record for it. Run again, it redoes only that run (the
   first's record untouched) and the table equals the local one; across both
   invocations every run is reported done exactly once.
4. Bad input: another sweep into a folder that holds one, `sweep merge` of a
   folder without a sweep: exit 2 with what and where.
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
EQUAL = os.path.join(HERE, "..", "..", "scripts", "sweep_tables_equal.py")


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(args, expect_exit):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=900)
    print("$ " + " ".join(args) + "\n" + p.stdout)
    if p.returncode != expect_exit:
        fail("exit %d, expected %d" % (p.returncode, expect_exit))
    return p.stdout


def table(path):
    with open(os.path.join(path, "sweep.csv"), newline="") as f:
        return list(csv.DictReader(f))


def tables_equal(a, b):
    p = subprocess.run([sys.executable, EQUAL, os.path.join(a, "sweep.csv"), os.path.join(b, "sweep.csv")],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout)
    if p.returncode != 0:
        fail("the tables of %s and %s differ" % (a, b))


def done_lines(out):
    """Names the sweep reported done ("  [i/n] NAME   done")."""
    names = []
    for line in out.splitlines():
        w = line.split()
        if len(w) == 3 and w[0].startswith("[") and w[2] == "done":
            names.append(w[1])
    return names


def main():
    exe, sweep, work = sys.argv[1], sys.argv[2], sys.argv[3]
    extra = sys.argv[4:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    local, shards, stopped = (os.path.join(work, d) for d in ("local", "shards", "stopped"))

    out = run([exe, "sweep", sweep, "--out", local, "--jobs", "2"] + extra, 0)
    rows = table(local)
    if len(rows) < 2 or any(r["exit_code"] != "0" or r["shard"] != "1/1" for r in rows):
        fail("the local sweep's table: %s" % rows)
    names = [r["name"] for r in rows]

    run([exe, "sweep", sweep, "--out", shards, "--shard", "2/2", "--jobs", "1"] + extra, 0)
    rows = table(shards)
    if [r["name"] for r in rows] != names:
        fail("shard 2/2's table lists %s, not the sweep's %s" % ([r["name"] for r in rows], names))
    for i, r in enumerate(rows):
        mine = i % 2 == 1
        if (r["exit_code"] == "0") != mine or (r["shard"] == "2/2") != mine:
            fail("after shard 2/2 alone, row %s: exit code %r, shard %r" % (r["name"], r["exit_code"], r["shard"]))
    out = run([exe, "sweep", sweep, "--out", shards, "--shard", "1/2", "--jobs", "1"] + extra, 0)
    if "all %d runs done" % len(names) not in out:
        fail("shard 1/2 did not report the sweep complete")
    tables_equal(local, shards)
    if [r["shard"] for r in table(shards)] != ["%d/2" % (i % 2 + 1) for i in range(len(names))]:
        fail("the merged table does not name each run's shard")

    # Stopped half way: SIGTERM while the second run drives.
    args = [exe, "sweep", sweep, "--out", stopped, "--jobs", "1"] + extra
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    first = os.path.join(stopped, names[0] + ".done.json")
    second = os.path.join(stopped, names[1])
    t0 = time.time()
    while not (os.path.exists(first) and os.path.isdir(second)) and time.time() - t0 < 600 and p.poll() is None:
        time.sleep(0.05)
    if p.poll() is not None:
        fail("the sweep ended before it could be stopped: %s" % p.communicate()[0])
    time.sleep(0.3)  # the second run is under way
    p.send_signal(signal.SIGTERM)
    out1 = p.communicate(timeout=120)[0]
    print("$ " + " ".join(args) + "  (SIGTERM during the second run)\n" + out1)
    if p.returncode != 130:
        fail("a stopped sweep exited %d, expected 130" % p.returncode)
    if "left undone (stopped)" not in out1:
        fail("the stopped sweep did not say what it left undone")
    if os.path.exists(os.path.join(stopped, names[1] + ".done.json")):
        fail("the interrupted run has a record: it would never be redone")
    first_record = open(first).read()
    first_mtime = os.stat(first).st_mtime_ns
    out2 = run(args, 0)
    if "(%d done before)" % 1 not in out2:
        fail("the resumed sweep did not skip the finished run")
    if open(first).read() != first_record or os.stat(first).st_mtime_ns != first_mtime:
        fail("the resumed sweep rewrote the finished run's record")
    done = done_lines(out1) + done_lines(out2)
    for n in names:
        if done.count(n) != 1:
            fail("%s reported done %d times over the stopped and the resumed sweep" % (n, done.count(n)))
    tables_equal(local, stopped)

    # Bad input.
    out = run([exe, "sweep", sweep, "--out", shards, "--mpc-time-cap", "7"], 2)
    if "sweep.json: the folder holds this sweep run with other options" not in out:
        fail("a sweep with other options into a folder that holds one: no clear error")
    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    out = run([exe, "sweep", "merge", empty], 2)
    if "sweep.json: cannot open the sweep's manifest" not in out:
        fail("sweep merge of a folder without a sweep: no clear error")
    print("sweep resume: %d runs; shards 2/2 then 1/2 equal to --jobs 2; stopped after run 1, resumed: each run "
          "done once, table equal" % len(names))
    return 0


if __name__ == "__main__":
    sys.exit(main())
