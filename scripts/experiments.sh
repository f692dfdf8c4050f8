#!/usr/bin/env bash
# The paper's experiments (sec. 5) from config/, each with its report page and
# the check of its claims; an index in OUT/report/index.md.
# Usage: scripts/experiments.sh [OUT]   (default runs/experiments; needs a release build)
set -uo pipefail
cd "$(dirname "$0")/.."
out="${1:-runs/experiments}"
bin=./build/apps/autodrive
# The project's Python (never the first python3 on PATH); the CLI's plots use
# the same one (recorded by the build, or $AUTODRIVE_PYTHON).
python="$(scripts/python.sh)"
report="$python scripts/report_experiments.py"
mkdir -p "$out/report"
status=0
step() { echo "== $*"; "$@" || { echo "   FAILED: $*"; status=1; }; }
# The runs whose claims are checked keep the MPC's wall-clock cap out of play
# (--mpc-time-cap 2): their outcome is then the same on a slow or busy machine
# (the planner's budgets are expansion counts, the seeds fixed), as in ctest.
# The shipped cap (35 ms) is what `autodrive run` uses by default; ctest's
# realtime.* tests run the lot scenarios with it.
cap=(--mpc-time-cap 2)

# 1. Parking, forward and reverse (the scenarios check their own claims).
step $bin run config/scenarios/reverse_parking.yaml --out "$out/reverse_parking" --check "${cap[@]}"
step $bin run config/scenarios/forward_parking.yaml --out "$out/forward_parking" --check "${cap[@]}"
# 2. Route tracking, Setting 1 vs Setting 2.
step $bin run config/scenarios/route_setting1.yaml --out "$out/route_setting1" --check "${cap[@]}"
step $bin run config/scenarios/route_setting2.yaml --out "$out/route_setting2" --check "${cap[@]}"
# The two baselines beside them (no claims): the PID and pure pursuit.
step $bin run config/scenarios/route_pid.yaml --out "$out/route_pid" --check --no-plots
step $bin run config/scenarios/route_pure_pursuit.yaml --out "$out/route_pure_pursuit" --check --no-plots
step $report route "$out/route_setting1" "$out/route_setting2" --out "$out/report" --check --require-figures \
  --extra PID="$out/route_pid" --extra "pure pursuit=$out/route_pure_pursuit"
# 3. Double lane change, MPC vs PID (and pure pursuit) at 40, 60 and 80 km/h.
#    At 40 and 60 the MPC passes and beats the PID; 80 km/h needs about
#    15 m/s^2, beyond the tyres (friction coefficient 1.0), so there every
#    controller must touch a cone (--beyond-grip).
for v in 40 60 80; do
  step $bin run config/scenarios/dlc_mpc_$v.yaml --out "$out/dlc_mpc_$v" --no-plots "${cap[@]}"
  step $bin run config/scenarios/dlc_pid_$v.yaml --out "$out/dlc_pid_$v" --no-plots
  step $bin run config/scenarios/dlc_pure_pursuit_$v.yaml --out "$out/dlc_pure_pursuit_$v" --no-plots
  grip=()
  [[ $v == 80 ]] && grip=(--beyond-grip)
  step $report dlc "$out/dlc_mpc_$v" "$out/dlc_pid_$v" --extra "pure pursuit=$out/dlc_pure_pursuit_$v" \
    --name dlc_$v --out "$out/report" --check --require-figures "${grip[@]}"
done
# 4. Energy study: ten weight sets and the PID on the route.
rm -rf "${out:?}/energy"  # a sweep folder resumes: start this one anew
step $bin sweep config/sweeps/energy.yaml --out "$out/energy" "${cap[@]}"
step $report energy "$out/energy" --out "$out/report" --check --require-figures
# 5. Integral test: MANUAL to the entrance, AUTO, the box, emergency stop, re-plan, park;
#    then over 50 seeds (Monte Carlo).
step $bin run config/scenarios/integral.yaml --out "$out/integral" --check "${cap[@]}"
rm -rf "${out:?}/integral_monte_carlo"  # a sweep folder resumes: start this one anew
step $bin sweep config/sweeps/integral_monte_carlo.yaml --out "$out/integral_monte_carlo" "${cap[@]}"
step $report sweep "$out/integral_monte_carlo" --name integral_monte_carlo --min-success 1.0 --out "$out/report" \
  --title "Integral test over 50 seeds (sensor noise, start, obstacle position and trigger)" --check --require-figures
# Beyond the paper: every free space of the lot, forward-in and reverse-in.
rm -rf "${out:?}/parking_all_spaces"  # a sweep folder resumes: start this one anew
step $bin sweep config/sweeps/parking_all_spaces.yaml --out "$out/parking_all_spaces" "${cap[@]}"
step $report sweep "$out/parking_all_spaces" --name parking_all_spaces --min-success 1.0 --out "$out/report" \
  --title "Parking into every free space, forward-in and reverse-in (MPC)" --check --require-figures

pages=(route dlc_40 dlc_60 dlc_80 energy integral_monte_carlo parking_all_spaces)
runs=(reverse_parking forward_parking route_setting1 route_setting2 integral)
step $report index --out "$out/report" "${pages[@]/#/--page=}" \
  $(for r in "${runs[@]}"; do echo "--run=$r=$out/$r"; done)
echo "== report: $out/report/index.md"
exit $status
