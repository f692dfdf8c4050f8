#!/usr/bin/env python3
"""Runs one command as a user would and checks what the user sees: its exit
code and its messages.

Usage: check_cli.py --exit N [--expect REGEX ...] [--reject REGEX ...] [--json-key K=V ...]
                    [--json-range K=LO:HI ...] -- COMMAND [ARGS ...]

  --exit N       the exit code the command must return (the README's contract:
                 0 ok, 1 a failed check or no path, 2 bad input, 3 internal error)
  --expect R     a regular expression that must match the command's output
                 (stdout and stderr together); may be repeated
  --reject R     one that must not match; may be repeated
  --json-key K=V stdout is JSON (after any leading lines) whose key K (a.b for
                 nesting) equals V (compared as JSON: 1, true, "x")
  --json-range K=LO:HI  the JSON's number K lies in [LO, HI]

A sanitizer report (AddressSanitizer, LeakSanitizer, UBSan's "runtime error:")
in the output fails the check whatever the exit code. Each failure is printed
with the command's output; exit 1 on any failure.
"""
import argparse
import json
import re
import subprocess
import sys

SANITIZER = re.compile(r"ERROR: (Address|Leak|Memory|Thread)Sanitizer|runtime error: |SUMMARY: UndefinedBehaviorSanitizer")


def json_value(doc, key):
    for part in key.split("."):
        if not isinstance(doc, dict) or part not in doc:
            raise KeyError(key)
        doc = doc[part]
    return doc


def main():
    argv = sys.argv[1:]
    if "--" not in argv:
        print(__doc__, file=sys.stderr)
        return 2
    split = argv.index("--")
    p = argparse.ArgumentParser()
    p.add_argument("--exit", type=int, required=True)
    p.add_argument("--expect", action="append", default=[])
    p.add_argument("--reject", action="append", default=[])
    p.add_argument("--json-key", action="append", default=[])
    p.add_argument("--json-range", action="append", default=[])
    a = p.parse_args(argv[:split])
    cmd = argv[split + 1:]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, errors="replace")
    out = r.stdout + r.stderr
    sys.stdout.write(r.stdout)
    sys.stdout.write(r.stderr)
    failures = []
    if r.returncode != a.exit:
        failures.append("exit code %d, expected %d" % (r.returncode, a.exit))
    if SANITIZER.search(out):
        failures.append("a sanitizer report in the output")
    for rx in a.expect:
        if not re.search(rx, out):
            failures.append("no match for %r" % rx)
    for rx in a.reject:
        if re.search(rx, out):
            failures.append("unwanted match for %r" % rx)
    if a.json_key or a.json_range:
        start = r.stdout.find("{")
        try:  # the first JSON object of stdout; lines may follow it
            doc = json.JSONDecoder().raw_decode(r.stdout[start:])[0] if start >= 0 else None
        except ValueError as e:
            doc = None
            failures.append("stdout is not JSON: %s" % e)
        for kv in a.json_range:
            key, _, bounds = kv.partition("=")
            lo, hi = (float(b) for b in bounds.split(":"))
            try:
                got = json_value(doc, key)
            except KeyError:
                failures.append("JSON has no key %s" % key)
                continue
            if not isinstance(got, (int, float)) or not lo <= got <= hi:
                failures.append("JSON %s = %s, expected within [%g, %g]" % (key, json.dumps(got), lo, hi))
        for kv in a.json_key:
            key, _, want = kv.partition("=")
            try:
                got = json_value(doc, key)
            except KeyError:
                failures.append("JSON has no key %s" % key)
                continue
            if got != json.loads(want):
                failures.append("JSON %s = %s, expected %s" % (key, json.dumps(got), want))
    for f in failures:
        print("check_cli: FAIL: %s: %s" % (" ".join(cmd[:2]), f), file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
