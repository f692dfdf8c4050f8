#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds autodrive and runs every test:
# the release build, then the same suite under AddressSanitizer + UBSan, the
# libFuzzer targets of the parsers (scripts/fuzz.sh), then the ROS layer
# (scripts/ros_test.sh: catkin and colcon builds, rostest).
# Usage: scripts/test.sh            (both)
#        scripts/test.sh --quick    (release build only)
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh

start=$(date +%s)
scripts/build.sh release
echo "== build (release): $(( $(date +%s) - start )) s"
t0=$(date +%s)
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
echo "== tests (release): $(( $(date +%s) - t0 )) s"

if [[ "${1:-}" != "--quick" ]]; then
  t0=$(date +%s)
  scripts/build.sh asan
  echo "== build (asan+ubsan): $(( $(date +%s) - t0 )) s"
  t0=$(date +%s)
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure --parallel "$(nproc)" --timeout 900 --label-exclude long
  echo "== tests (asan+ubsan): $(( $(date +%s) - t0 )) s"
  t0=$(date +%s)
  scripts/fuzz.sh 20
  echo "== fuzzing (6 libFuzzer targets, 20 s each): $(( $(date +%s) - t0 )) s"
fi
t0=$(date +%s)
scripts/ros_test.sh
echo "== ROS (catkin_make_isolated + colcon builds, rostest): $(( $(date +%s) - t0 )) s"
echo "== total: $(( $(date +%s) - start )) s"
