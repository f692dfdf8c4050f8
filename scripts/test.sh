#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds autodrive and runs every test:
# the release build and its whole suite; the same code under AddressSanitizer
# + UBSan with the unit tests and the short scenarios (not the sweeps, label
# "long": the same code paths, run once in the release build); the libFuzzer
# targets of the parsers (scripts/fuzz.sh); the cluster sweep on a one-node
# Slurm (scripts/slurm_test.sh); then the ROS layer (scripts/ros_test.sh:
# clean catkin and colcon builds, rostest, RViz).
# Prints a table of the stages' times at the end, also when a stage fails.
# Usage: scripts/test.sh            (everything)
#        scripts/test.sh --quick    (set-up, release build and its tests only)
set -euo pipefail
cd "$(dirname "$0")/.."

stages=()
start=$(date +%s)
table() {
  local rc=$?
  echo
  echo "== stage times"
  printf '   %-40s %6s\n' "stage" "s"
  for row in "${stages[@]}"; do printf '   %-40s %6s\n' "${row%%|*}" "${row##*|}"; done
  printf '   %-40s %6s\n' "total" "$(( $(date +%s) - start ))"
  [[ $rc -eq 0 ]] || echo "== FAILED (exit $rc) in the stage after the last one listed"
}
trap table EXIT
stage() {  # stage NAME COMMAND...: runs it, records its time
  local name="$1" t0
  shift
  t0=$(date +%s)
  echo "== $name"
  "$@"
  stages+=("$name|$(( $(date +%s) - t0 ))")
  echo "== $name: ${stages[-1]##*|} s"
}

# A sanitizer report fails the test that shows it: both abort (UBSan's
# default is to print and go on, exiting 1 at most).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1

stage "set-up (scripts/setup.sh)" scripts/setup.sh
stage "build (release)" scripts/build.sh release
stage "tests (release)" ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 900

if [[ "${1:-}" != "--quick" ]]; then
  stage "build (asan+ubsan)" scripts/build.sh asan -DAUTODRIVE_BUILD_BENCHMARKS=OFF
  stage "tests (asan+ubsan, not long)" \
    ctest --test-dir build-asan --output-on-failure --parallel "$(nproc)" --timeout 900 --label-exclude long
  stage "fuzzing (scripts/fuzz.sh)" scripts/fuzz.sh
  stage "Slurm sweep (scripts/slurm_test.sh)" scripts/slurm_test.sh build
  stage "CMake 3.16 (scripts/cmake_min_test.sh)" scripts/cmake_min_test.sh
  stage "ROS (scripts/ros_test.sh)" scripts/ros_test.sh
fi
