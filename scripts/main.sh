#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: set up, build, and run the paper's
# experiments (scripts/experiments.sh: parking, route tracking with both
# settings, the double lane change MPC vs PID, the energy study, the integral
# test) with their reports, plus an emergency stop with re-planning and the
# vehicle demo. Everything lands in runs/ (or $1); the index is
# runs/experiments/report/index.md.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
scripts/build.sh release
out="${1:-runs}"
status=0
scripts/experiments.sh "$out/experiments" || status=1
./build/apps/autodrive run config/scenarios/aisle_obstacle.yaml --out "$out/aisle_obstacle" --check || status=1
./build/apps/autodrive demo --vehicle config/evan.yaml --out "$out/demo"
exit $status
