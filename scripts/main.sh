#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: set up, build, and run the best
# available end-to-end demo. Until the scenario runner exists this is the
# vehicle demo (full-pedal launch, steady circle, regenerative stop) of the
# four-wheel e-van plant; results land in runs/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
scripts/build.sh release
out="${1:-runs/demo}"
./build/apps/autodrive demo --vehicle config/evan.yaml --out "$out"
