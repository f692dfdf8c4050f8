#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: set up, build, and run the paper's
# experiments (scripts/experiments.sh: parking, route tracking with both
# settings, the double lane change MPC vs PID, the energy study, the integral
# test) with their reports, plus an emergency stop with re-planning and the
# vehicle demo. Everything lands in runs/ (or $1); the index is
# runs/experiments/report/index.md. Ends with a summary: each report page's
# claims, each run, and the figures made or missing.
set -euo pipefail
cd "$(dirname "$0")/.."

start=$(date +%s)
scripts/setup.sh
scripts/build.sh release
out="${1:-runs}"
status=0
scripts/experiments.sh "$out/experiments" || status=1
./build/apps/autodrive run config/scenarios/aisle_obstacle.yaml --out "$out/aisle_obstacle" --check || status=1
./build/apps/autodrive demo --vehicle config/evan.yaml --out "$out/demo" > "$out/demo.log" || status=1

index="$out/experiments/report/index.md"
echo
echo "== autodrive main job: $(( $(date +%s) - start )) s, $([[ $status == 0 ]] && echo "every step passed" || echo "SOME STEPS FAILED (see FAILED above)")"
grep '^- ' "$index" | sed 's/ (\[folder\]([^)]*))//; s/\[\([^]]*\)\]([^)]*)/\1/g; s/^- /   /'
echo "   figures: $(grep -c 'figure: \|\.png\](' "$index") linked, $(grep -c 'missing' "$index") missing"
echo "   aisle_obstacle (emergency stop, re-plan): $out/aisle_obstacle/map.png; vehicle demo: $out/demo/summary.json"
echo "== open $index"
exit $status
