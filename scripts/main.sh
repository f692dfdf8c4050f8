#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: set up, build, and run the
# end-to-end scenarios that work today: reverse parking with the MPC (plan,
# track, park) and an emergency stop with re-planning; plus the vehicle demo.
# Run folders (run.csv, summary.json, plots) land in runs/ (or $1).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
scripts/build.sh release
out="${1:-runs}"
./build/apps/autodrive run config/scenarios/reverse_parking.yaml --out "$out/reverse_parking" --check
./build/apps/autodrive run config/scenarios/aisle_obstacle.yaml --out "$out/aisle_obstacle" --check
./build/apps/autodrive demo --vehicle config/evan.yaml --out "$out/demo"
