#!/usr/bin/env bash
# The cluster sweep on a real one-node Slurm (scripts/slurm_local.sh):
#  1. test/data/sweep_integral_12.yaml (the integral test, 12 seeds) on this
#     machine with --jobs 2, then as a Slurm array of 4 tasks (--slurm
#     --shards 4 --wait): the merged sweep.csv equals the local table in every
#     column but the wall-clock times and the shard (scripts/sweep_tables_equal.py),
#     and the report page of the merged table passes (all 12 parked);
#  2. the same sweep submitted again into a new folder, array task 2 cancelled
#     (scancel JOB_2) once it has finished a run and is in its next one: the
#     merge reports runs not done; the same sweep resubmitted finishes only
#     those, and every run is reported done exactly once over both jobs' task
#     logs; the table equals the local one.
# Prints the wall times side by side (local --jobs 2 against the array).
# Usage: scripts/slurm_test.sh [BUILD_DIR] [WORKDIR]   (default build, ~/.cache/autodrive/slurm_test)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$repo/build}" && pwd)"
work="${2:-${XDG_CACHE_HOME:-$HOME/.cache}/autodrive/slurm_test}"
exe="$build/apps/autodrive"
sweep="$repo/test/data/sweep_integral_12.yaml"
py="$("$repo/scripts/python.sh")"
cap=(--mpc-time-cap 2)  # the MPC's wall-clock cap out of play: the same runs on a loaded machine

rm -rf "$work"
mkdir -p "$work"
trap '"$repo/scripts/slurm_local.sh" stop > /dev/null 2>&1 || true' EXIT
t0=$(date +%s)
eval "$("$repo/scripts/slurm_local.sh" start | tail -1)"
echo "== slurm: one node up in $(( $(date +%s) - t0 )) s ($(sinfo -h -o '%n %c CPUs %t'))"

now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
fail() { echo "== slurm test: FAILED: $*"; exit 1; }

# 1. Local, then the array; the tables compared.
t=$(now)
"$exe" sweep "$sweep" --out "$work/local" --jobs 2 "${cap[@]}" > "$work/local.log" 2>&1 \
  || { tail -20 "$work/local.log"; fail "the local sweep"; }
local_s=$(secs "$t" "$(now)")
t=$(now)
"$exe" sweep "$sweep" --out "$work/array" --slurm --shards 4 --wait "${cap[@]}" > "$work/array.log" 2>&1 \
  || { cat "$work/array.log"; fail "the array job"; }
array_s=$(secs "$t" "$(now)")
cat "$work/array.log"
"$py" "$repo/scripts/sweep_tables_equal.py" "$work/local/sweep.csv" "$work/array/sweep.csv" \
  || fail "the array's table differs from the local one"
shards=$(cut -d, -f16 "$work/array/sweep.csv" | tail -n +2 | sort -u | tr '\n' ' ')
[[ "$shards" == "1/4 2/4 3/4 4/4 " ]] || fail "the table's shards are '$shards', not the 4 tasks"
echo "== slurm: 12 runs, local --jobs 2 ${local_s} s, Slurm array of 4 tasks ${array_s} s (submit to merged)"
# The experiment's report page from the merged table (with its figure).
"$py" "$repo/scripts/report_experiments.py" sweep "$work/array" --name integral_12 --min-success 1.0 \
  --out "$work/report" --check || fail "the report of the merged table"
[[ -s "$work/report/integral_12_kpis.png" ]] || fail "the report page has no figure"

# 2. A task cancelled half way, the sweep resubmitted.
out="$work/cancelled"
"$exe" sweep "$sweep" --out "$out" --slurm --shards 4 --max-parallel 2 "${cap[@]}" > "$work/cancel_submit.log" 2>&1 \
  || { cat "$work/cancel_submit.log"; fail "the submission"; }
job=$(sed -n 's/^slurm: submitted job \([0-9]*\):.*/\1/p' "$work/cancel_submit.log")
[[ -n "$job" ]] || fail "no job id in $(cat "$work/cancel_submit.log")"
# Task 2 runs shard 2/4: runs 2, 6 and 10 of the sweep (integral_seed2, 6, 10).
for _ in $(seq 600); do
  [[ -f "$out/integral_seed2.done.json" && -d "$out/integral_seed6" ]] && break
  sleep 0.1
done
[[ -f "$out/integral_seed2.done.json" && -d "$out/integral_seed6" ]] || fail "task 2 did not reach its second run"
sleep 0.5
state=$(squeue -h -j "${job}_2" -o %T 2> /dev/null || true)
[[ "$state" == "RUNNING" ]] || fail "task 2 is '$state', not RUNNING, when it is to be cancelled"
scancel "${job}_2"
echo "== slurm: cancelled task ${job}_2 in its second run"
for _ in $(seq 600); do
  [[ -z "$(squeue -h -j "$job" 2> /dev/null)" ]] && break
  sleep 0.5
done
[[ -z "$(squeue -h -j "$job" 2> /dev/null)" ]] || fail "job $job did not end"
echo "== slurm: task 2 ended $(scontrol show job -o "${job}_2" | grep -o 'JobState=[A-Z]*')"
if "$exe" sweep merge "$out" > "$work/merge_partial.log" 2>&1; then
  cat "$work/merge_partial.log"; fail "the merge after a cancelled task says the sweep is complete"
fi
cat "$work/merge_partial.log"
grep -q "not done" "$work/merge_partial.log" || fail "the merge does not say what is not done"
[[ ! -f "$out/integral_seed6.done.json" ]] || fail "the cancelled run has a record (it would never be redone)"
"$exe" sweep "$sweep" --out "$out" --slurm --shards 4 --wait "${cap[@]}" > "$work/resubmit.log" 2>&1 \
  || { cat "$work/resubmit.log"; fail "the resubmitted sweep"; }
cat "$work/resubmit.log"
"$py" "$repo/scripts/sweep_tables_equal.py" "$work/local/sweep.csv" "$out/sweep.csv" \
  || fail "after the resubmission the table differs from the local one"
# Every run reported done once over the task logs of both jobs.
counts=$(cat "$out"/slurm/task_*.log | awk 'NF == 3 && $1 ~ /^\[/ && $3 == "done" { n[$2]++ } END { for (k in n) print k, n[k] }' | sort)
echo "$counts" | awk '{ print "   " $0 }'
[[ $(echo "$counts" | wc -l) -eq 12 ]] || fail "not all 12 runs reported done"
if echo "$counts" | awk '$2 != 1 { bad = 1 } END { exit !bad }'; then fail "a run was done more than once"; fi
job2=$(sed -n 's/^slurm: submitted job \([0-9]*\):.*/\1/p' "$work/resubmit.log")
redone=$(cat "$out/slurm/task_${job2}"_*.log | awk 'NF == 3 && $1 ~ /^\[/ && $3 == "done" { n++ } END { print n + 0 }')
[[ $redone -eq 2 ]] || fail "the resubmission ran $redone runs, not the 2 that task 2 had not finished (seeds 6 and 10)"
echo "== slurm: the resubmission ran $redone runs (those task 2 had not finished), every run done exactly once"
echo "== slurm test: passed"
