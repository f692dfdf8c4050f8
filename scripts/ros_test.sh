#!/usr/bin/env bash
# The ROS 1 layer, built the two ways a ROS user builds it and tested with a
# real roscore: a catkin_make_isolated workspace and a colcon workspace whose
# src/ holds a symlink to this repository (the repository is one ROS package,
# package.xml at its root). Both are built from clean on every run (ccache
# keeps that fast): an incremental build would keep the binaries and message
# headers of a removed or renamed node or message, and the tests would still
# find them. The car-side nodes (stack, can_bridge, hmi) must not link the
# simulator (ldd) nor include its headers (the configure check, also shown to
# refuse a bad file). The colcon install: rospack must find the package
# there, and the whole stack is started from it (roslaunch, all four nodes and
# the CAN bridge, the installed launch file, scenario, stack file and maps)
# and parks the van. Then, in the catkin workspace, with the shipped MPC cap
# and deadline: the parity tests park.test, obstacle.test and integral.test,
# five runs each, whose events (mode changes, emergency stops, plans,
# re-plans, parked, in order) must equal those of `autodrive run` on the same
# scenario (computed here with the workspace's CLI); can.test (through the CAN
# bridge); the fault tests (a GPS dropout: stop, localised again, park; a
# stuck steering actuator: stop); a real click in RViz under Xvfb selects a
# space and the recorder's video and still show it; and nodes given bad
# parameters exit 2 with a clear message.
# Usage: scripts/ros_test.sh [WORKDIR]   (needs scripts/setup.sh)
# WORKDIR (default ~/.cache/autodrive/ros) holds the two workspaces; it must be
# outside the repository, or rosrun and roslaunch, which search the package's
# folder, would find the workspaces' copies of the nodes and files too.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
work="${1:-${XDG_CACHE_HOME:-$HOME/.cache}/autodrive/ros}"
case "$work/" in "$repo"/*) echo "ros_test.sh: $work is inside the repository" >&2; exit 2 ;; esac
# Debian's ROS tools are Debian's Python's: keep a pyenv or venv python3 out of their way.
export PATH="/usr/bin:/bin:$PATH"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

# The project's Python (check_still.py); Debian's ROS tools keep /usr/bin/python3.
py="$("$repo/scripts/python.sh")"
stage_t0=0
stage_start() { stage_t0=$(date +%s); }
stage_secs() { echo "$(( $(date +%s) - stage_t0 )) s"; }

# rosdep resolves every key of package.xml (Debian's database for the ROS
# packages, ros/rosdep.yaml for the core's system libraries; no network: an
# empty rosdistro index) and finds each installed: what `rosdep install
# --from-paths src --ignore-src` would install on a fresh machine.
stage_start
rd="$work/rosdep"
rm -rf "$rd" && mkdir -p "$rd/sources.list.d"
cp /etc/ros/rosdep/sources.list.d/10-debian.list "$rd/sources.list.d/"
echo "yaml file://$repo/ros/rosdep.yaml" > "$rd/sources.list.d/30-autodrive.list"
printf 'type: index\nversion: 4\ndistributions: {}\n' > "$rd/index-v4.yaml"
rosdep_env=(env ROSDEP_SOURCE_PATH="$rd/sources.list.d" ROSDISTRO_INDEX_URL="file://$rd/index-v4.yaml" ROS_HOME="$rd/home")
# (`rosdep check` passes a key it cannot resolve: install --simulate does not,
# and prints nothing when every package is installed.)
if "${rosdep_env[@]}" rosdep update > "$rd/update.log" 2>&1 &&
   "${rosdep_env[@]}" rosdep install --from-paths "$repo" --ignore-src --simulate > "$rd/check.log" 2>&1 &&
   ! grep -q . "$rd/check.log" &&
   "${rosdep_env[@]}" rosdep install --from-paths "$repo" --ignore-src --simulate --reinstall > "$rd/all.log" 2>&1; then
  echo "== rosdep: $("${rosdep_env[@]}" rosdep keys --from-paths "$repo" --ignore-src | wc -l) keys of package.xml, $(grep -c 'apt-get install' "$rd/all.log") Debian packages, all installed ($(stage_secs))"
else
  cat "$rd/update.log" "$rd/check.log"; echo "== rosdep: FAILED"; exit 1
fi

# From clean: nothing of a previous run's build survives (build and result
# folders of both tools; src/ keeps only the link to this repository).
stage_start
for ws in catkin_ws colcon_ws; do
  rm -rf "$work/$ws"/{build,devel,install,log,logs,build_isolated,devel_isolated,install_isolated}
  mkdir -p "$work/$ws/src"
  ln -sfn "$repo" "$work/$ws/src/autodrive"
done
echo "== clean workspaces: $(stage_secs)"
stage_start
(cd "$work/catkin_ws" && catkin_make_isolated -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > build.log 2>&1) \
  || { tail -40 "$work/catkin_ws/build.log"; echo "== catkin_make_isolated: FAILED"; exit 1; }
echo "== catkin_make_isolated (clean): $(stage_secs)"
stage_start
(cd "$work/colcon_ws" && colcon build --cmake-args -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > build.log 2>&1) \
  || { tail -40 "$work/colcon_ws/build.log"; echo "== colcon build: FAILED"; exit 1; }
echo "== colcon build (clean): $(stage_secs)"

# The car side never links nor includes the simulator; the sim node does link it.
lib="$work/catkin_ws/devel_isolated/autodrive/lib/autodrive"
for node in stack can_bridge hmi; do
  if ldd "$lib/$node" | grep -q 'libautodrive_sim'; then echo "== car side: $node links autodrive::sim: FAILED"; exit 1; fi
done
ldd "$lib/sim" | grep -q 'libautodrive_sim' || { echo "== the sim node does not link autodrive::sim (is the ldd check blind?)"; exit 1; }
printf '#include <ros/ros.h>\n#include "autodrive/sim/world.hpp"\n' > "$work/car_side_bad.cpp"
if cmake -DFILES="$work/car_side_bad.cpp" -P "$repo/ros/cmake/car_side_check.cmake" > /dev/null 2>&1; then
  echo "== car side: the configure check let a sim include through: FAILED"; exit 1
fi
echo "== car side: stack, can_bridge and hmi link no autodrive::sim (ldd; sim does); the configure check refuses a car-side file that includes autodrive/sim/"

# A private master on a free port (one for each check that starts its own).
start_master() {  # start_master LOG: sets ROS_MASTER_URI and master_pid, waits for it
  local log="$1" i try
  for try in 1 2 3 4 5; do  # a random port may be taken: another one
    export ROS_MASTER_URI="http://localhost:$(( 20000 + RANDOM % 20000 ))"
    roscore -p "${ROS_MASTER_URI##*:}" > "$log" 2>&1 &
    master_pid=$!
    for i in $(seq 50); do
      kill -0 "$master_pid" 2> /dev/null || break  # it gave up (e.g. the port is in use)
      rostopic list > /dev/null 2>&1 && return 0
      sleep 0.2
    done
    kill -INT "$master_pid" 2> /dev/null || true
    wait "$master_pid" 2> /dev/null || true
  done
  echo "== roscore did not come up (see $log)"; return 1
}
pids_to_stop=()
stop_started() {  # SIGINT, then SIGKILL, to what this script started (by pid)
  local p
  for p in "${pids_to_stop[@]}"; do kill -INT "$p" 2> /dev/null || true; done
  for p in "${pids_to_stop[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2> /dev/null || break; sleep 0.2; done
    kill -KILL "$p" 2> /dev/null || true
  done
  pids_to_stop=()
}
trap stop_started EXIT

# The colcon install: rospack finds the package there (a failed lookup fails
# the script), every node resolves to the install's lib/autodrive, and the
# stack started from it with roslaunch (sim, stack, hmi and can_bridge, the
# installed launch file, scenario, stack file and maps; the shipped MPC
# cap) parks the van in B05 through the CAN bridge. The test node is park_test
# from the colcon build (rostest would need it installed): it only watches
# and selects. Each node's process is checked to run the install's binary.
colcon_check() {
  local install="$work/colcon_ws/install" share exe node pid i rc log="$work/colcon_park.log"
  set +u
  # shellcheck disable=SC1091
  source "$install/setup.bash"
  set -u
  if ! share=$(rospack find autodrive); then
    echo "== colcon install: rospack find autodrive failed"; return 1
  fi
  if [[ "$(realpath "$share")" != "$(realpath "$install/autodrive/share/autodrive")" ]]; then
    echo "== colcon install: rospack finds autodrive at $share, not in $install"; return 1
  fi
  for node in sim stack hmi can_bridge; do
    if ! exe=$(catkin_find --without-underlays --libexec autodrive "$node") ||
       [[ ! -x "$exe" || "$(realpath "$exe")" != "$(realpath "$install/autodrive/lib/autodrive/$node")" ]]; then
      echo "== colcon install: node $node resolves to '${exe:-nothing}', not $install/autodrive/lib/autodrive/$node"
      return 1
    fi
  done
  start_master "$work/colcon_roscore.log" || return 1
  pids_to_stop+=("$master_pid")
  roslaunch autodrive sim_stack.launch rate:=4.0 lockstep_wait:=5.0 can:=true \
    can_port:=$(( 30000 + RANDOM % 10000 )) > "$work/colcon_launch.log" 2>&1 &
  pids_to_stop+=($!)
  for i in $(seq 150); do rostopic list 2> /dev/null | grep -q '^/clock$' && break; sleep 0.2; done
  set +e
  timeout 300 "$work/colcon_ws/build/autodrive/devel/lib/autodrive/park_test" \
    _space:=B05 _sim_time_limit_s:=120 _expect_gate_auto:=true > "$log" 2>&1
  rc=$?
  set -e
  for node in sim stack hmi can_bridge; do
    pid=$(rosnode info "/$node" 2> /dev/null | sed -n 's/^Pid: //p')
    exe=$(readlink "/proc/${pid:-0}/exe" 2> /dev/null || true)
    if [[ -z "$exe" || "$exe" != "$(realpath "$install/autodrive/lib/autodrive/$node")" ]]; then
      echo "== colcon install: /$node runs '${exe:-nothing}', not the install's"; rc=1
    fi
  done
  stop_started
  if [[ $rc -eq 0 ]] && grep -a -q '^\[  PASSED  \] 1 test' "$log"; then
    echo "== colcon install: rospack finds $share; the stack from it: $(grep -a -o 'parked in.*' "$log" | tail -1) ($(stage_secs))"
  else
    tail -30 "$log"; tail -30 "$work/colcon_launch.log"; echo "== colcon install: FAILED"; return 1
  fi
}
stage_start
( trap stop_started EXIT; colcon_check ) || exit 1

set +u
source "$work/catkin_ws/devel_isolated/setup.bash"
set -u
fail=0
"$work/catkin_ws/devel_isolated/autodrive/lib/autodrive/conversions_test" --gtest_brief=1 || fail=1
# The ROS tools find the package's messages (msg/ at the package root).
if rosmsg show autodrive/DriveCommand > "$work/rosmsg.log" 2>&1 && grep -q "steering_rad" "$work/rosmsg.log"; then
  echo "== rosmsg show autodrive/DriveCommand: $(wc -l < "$work/rosmsg.log") fields"
else
  cat "$work/rosmsg.log"; echo "== rosmsg show autodrive/DriveCommand: FAILED"; fail=1
fi
# rostest --text exits 0 even when its gtest fails ("overall test result is not
# accurate when --text is enabled"): the test's own verdict decides.
run_rostest() {  # run_rostest NAME LABEL [ARG:=VALUE...]: ros/test/NAME.test, its log in $work/rostest_LABEL.log
  local name="$1" label="$2" log="$work/rostest_$2.log" t0
  shift 2
  t0=$(date +%s)
  if rostest --text "$repo/ros/test/$name.test" "$@" > "$log" 2>&1 &&
     grep -a -q '^\[  PASSED  \] 1 test' "$log" && ! grep -a -q '^\[  FAILED  \]' "$log"; then
    echo "== rostest $label: passed, $(grep -a -o -E '(parked in|fault:).*' "$log" | tail -1) ($(( $(date +%s) - t0 )) s)"
    grep -a -o -E '^(parity|fault|diagnostics|dynamic_reconfigure|emergency stop|handover after|search tree|CAN gate|rig|can_bridge): .*' "$log" |
      sed 's/^/   /' || true
  else
    grep -a -E '^[0-9]+\.[0-9]+ [a-z_]+' "$log" | sed 's/^/   event: /' || true
    tail -40 "$log"; echo "== rostest $label: FAILED"; fail=1
  fi
}

# Parity: the events of `autodrive run` on the same scenario (deterministic,
# the MPC's cap out of play), as the tokens the test node compares: the mode
# changes with their mode, emergency_stop, plan, replan, parked, in order.
cli="$work/catkin_ws/build_isolated/autodrive/apps/autodrive"
expected_events() {  # expected_events SCENARIO: prints the tokens
  local sc="$1" out="$work/cli_$(basename "$1" .yaml)"
  "$cli" run "$sc" --out "$out" --deterministic --mpc-time-cap 2 --no-plots > "$out.log" 2>&1 ||
    { cat "$out.log" >&2; return 1; }
  /usr/bin/python3 - "$out/summary.json" <<'PY'
import json, sys
tokens = []
for e in json.load(open(sys.argv[1]))["events"]:
    if e["type"] == "mode":
        tokens.append("mode:" + e["detail"])
    elif e["type"] in ("emergency_stop", "plan", "replan", "parked"):
        tokens.append(e["type"])
print(" ".join(tokens))
PY
}
stage_start
declare -A parity_scenario=([park]=reverse_parking [obstacle]=obstacle_replan [integral]=integral)
for t in park obstacle integral; do
  want=$(expected_events "$repo/config/scenarios/${parity_scenario[$t]}.yaml") || { echo "== autodrive run ${parity_scenario[$t]}: FAILED"; exit 1; }
  echo "== parity $t.test: autodrive run ${parity_scenario[$t]}: $want"
  for run in 1 2 3 4 5; do
    run_rostest "$t" "$t.test (parity run $run of 5)" expected_events:="$want"
  done
done
echo "== parity tests: $(stage_secs)"
stage_start
run_rostest can can.test                    # park.test through the can_bridge's gate and a CAN bus, the sim as the rig
run_rostest fault_gps_dropout fault_gps_dropout.test        # no fixes for 4 s: stop, localised again, park
run_rostest fault_steering_stuck fault_steering_stuck.test  # the actuator stuck: stop
echo "== can and fault tests: $(stage_secs)"

# The GUI and the off-screen recorder: real RViz under Xvfb. A real click
# (xdotool) on space B05's interactive marker (the hmi node's, RViz's Interact
# tool) selects it, a path to it appears (the planner's status) and the van
# parks; the recording has frames and its still at 8 s shows the map and the
# path (pixel colours; the final still may show only a correction's short
# path). Then the same with RViz's 2D Nav Goal tool: a click on the tool and
# on B05.
gui_test() {  # gui_test SELECT_BY what
  local by="$1" what="$2" t0 rec frames
  t0=$(date +%s)
  rec="$work/record_$by"
  rm -rf "$rec"
  if AUTODRIVE_ROS_SETUP="$work/catkin_ws/devel_isolated/setup.bash" AUTODRIVE_RATE=2 AUTODRIVE_SELECT_BY="$by" \
     "$repo/scripts/record_rviz.sh" "$rec" B05 "8" > "$work/record_$by.log" 2>&1; then
    frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$rec/rviz.mp4")
    if grep -q "solved to B05" "$rec/planner_status.txt" && [[ "$frames" -ge 50 ]] &&
       "$py" "$repo/scripts/check_still.py" "$rec/still_8.png"; then
      echo "== GUI: $what in RViz: path to B05, parked; recorder: $frames frames, still with map and path ($(grep -c 'record_rviz.sh: click' "$work/record_$by.log") click(s), $(( $(date +%s) - t0 )) s)"
    else
      echo "== GUI ($what): FAILED (planner: $(cat "$rec/planner_status.txt"), $frames frames)"; fail=1
    fi
  else
    tail -20 "$work/record_$by.log"; echo "== GUI ($what): FAILED"; fail=1
  fi
}
gui_test space "a click on space B05's interactive marker"
gui_test goal "2D Nav Goal and a click on space B05"

# Bad parameters: one clear message and exit code 2, with a real master up.
stage_start
start_master "$work/roscore.log" || exit 1
pids_to_stop+=("$master_pid")
expect_exit2() {  # expect_exit2 "message part" node args...
  local want="$1"; shift
  set +e
  out=$(timeout 30 rosrun autodrive "$@" 2>&1)
  code=$?
  set -e
  if [[ $code -eq 2 && "$out" == *"$want"* ]]; then
    echo "== rosrun autodrive $1 (bad parameter): exit 2: $(echo "$out" | grep FATAL | head -1)"
  else
    echo "== rosrun autodrive $*: expected exit 2 with '$want', got $code: $out"; fail=1
  fi
}
lot="$repo/maps/parking_lot.lot.yaml"
# (rosrun leaves its _param:=value on the master: each node's missing-parameter case comes first)
expect_exit2 "/stack/stack: missing parameter" stack _lot:="$lot"
expect_exit2 "mpc.weights.w_v" stack _stack:="$repo/test/data/ros_bad_weight_stack.yaml" _lot:="$lot"
expect_exit2 "cannot open parking-lot file" stack _stack:="$repo/config/stack.yaml" _lot:="$repo/maps/no_such_lot.lot.yaml"
expect_exit2 "/stack/direction" stack _stack:="$repo/config/stack.yaml" _lot:="$lot" _direction:=sideways
expect_exit2 "missing parameter" sim
expect_exit2 "real_time_factor" sim _scenario:="$repo/config/scenarios/reverse_parking.yaml" _real_time_factor:=-1
expect_exit2 "mpc_timeout is a fault of the car computer" sim _scenario:="$repo/config/scenarios/fault_mpc_timeout.yaml"
expect_exit2 "has its own CAN loop" sim _scenario:="$repo/config/scenarios/fault_can_loss.yaml" _real_time_factor:=1 \
  _rig_bus:=socketcand://127.0.0.1:1/can0
expect_exit2 "unknown scheme" can_bridge _stack:="$repo/config/stack.yaml" _bus:=vcan0
expect_exit2 "/hmi/mode: expected AUTO or MANUAL, got 'SEMI'" hmi _lot:="$lot" _mode:=SEMI
echo "== bad parameters: $(stage_secs)"
exit $fail
