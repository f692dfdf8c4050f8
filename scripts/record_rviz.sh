#!/usr/bin/env bash
# Off-screen recorder: runs the simulated stack with real RViz (ros/rviz/autodrive.rviz)
# under Xvfb, selects a parking space, records the screen to OUT/rviz.mp4 (ffmpeg
# x11grab) until the van is parked, and saves stills: OUT/still_<t>.png at the
# chosen seconds of the video and OUT/still_final.png.
# Usage: scripts/record_rviz.sh OUT [SPACE=B05] [STILL_SECONDS="5 15"]
# AUTODRIVE_SELECT_BY=space selects the space with a real mouse click (xdotool)
# on it in RViz (the hmi node's interactive marker), =goal with RViz's 2D Nav
# Goal tool and a click on it; default: the /select_space topic.
# Needs a built workspace: AUTODRIVE_ROS_SETUP (default: the catkin workspace of
# scripts/ros_test.sh, ~/.cache/autodrive/ros/catkin_ws/devel_isolated/setup.bash).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
out="$1"
space="${2:-B05}"
stills="${3:-5 15}"
setup="${AUTODRIVE_ROS_SETUP:-${XDG_CACHE_HOME:-$HOME/.cache}/autodrive/ros/catkin_ws/devel_isolated/setup.bash}"
scenario="${AUTODRIVE_SCENARIO:-$repo/config/scenarios/reverse_parking.yaml}"
rate="${AUTODRIVE_RATE:-1.0}"
timeout_s="${AUTODRIVE_RECORD_TIMEOUT:-150}"
export PATH="/usr/bin:/bin:$PATH"
[[ -f "$setup" ]] || { echo "record_rviz.sh: no workspace at $setup (run scripts/ros_test.sh)" >&2; exit 2; }
set +u; source "$setup"; set -u
mkdir -p "$out"
out="$(cd "$out" && pwd)"

pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
}
trap cleanup EXIT

# A free display and a private master.
disp=99
while [[ -e /tmp/.X11-unix/X$disp || -e /tmp/.X$disp-lock ]]; do disp=$((disp + 1)); done
Xvfb ":$disp" -screen 0 1280x800x24 -nolisten tcp > "$out/xvfb.log" 2>&1 &
pids+=($!)
export DISPLAY=":$disp"
port=$(( 20000 + RANDOM % 20000 ))
export ROS_MASTER_URI="http://localhost:$port"
roscore -p "$port" > "$out/roscore.log" 2>&1 &
pids+=($!)
for i in $(seq 100); do rostopic list > /dev/null 2>&1 && break; sleep 0.2; done

roslaunch autodrive sim_stack.launch rviz:=true rate:="$rate" scenario:="$scenario" > "$out/launch.log" 2>&1 &
pids+=($!)
# RViz's window is up and has drawn the latched map.
for i in $(seq 150); do xdotool search --name "RViz" > /dev/null 2>&1 && break; sleep 0.2; done
xdotool search --name "RViz" > /dev/null || { echo "record_rviz.sh: RViz did not open (see $out/launch.log)" >&2; exit 1; }
sleep 4

ffmpeg -loglevel error -y -f x11grab -framerate 10 -video_size 1280x800 -i ":$disp" \
  -c:v libx264 -preset veryfast -pix_fmt yuv420p "$out/rviz.mp4" < /dev/null > "$out/ffmpeg.log" 2>&1 &
ffmpeg_pid=$!
pids+=($ffmpeg_pid)
sleep 2
select_by="${AUTODRIVE_SELECT_BY:-topic}"
if [[ "$select_by" == "space" || "$select_by" == "goal" ]]; then
  # A real click in RViz: on the space's interactive marker (the hmi node's;
  # RViz's Interact tool is active), or the 2D Nav Goal tool (toolbar) and
  # then the space. The space's pixel follows from ros/rviz/autodrive.rviz's view (top-down, centre
  # (33, 21.5) m, 15 px/m) and the render panel's centre in the 1280 x 800
  # window (640, 417: below the menu and tool bars, measured on a still).
  # The point is a quarter of the space's length from its centre: RViz picks
  # the topmost object under the pointer, and at the centre that is the
  # planner's text label (a marker, not interactive), so a click there does
  # not reach the interactive marker beneath it.
  # The project's Python (PyYAML): scripts/python.sh, not the PATH's (Debian's, first for ROS).
  read -r px py < <("$("$repo/scripts/python.sh")" - "$repo/maps/parking_lot.lot.yaml" "$space" <<'PY'
import math, sys, yaml
lot = yaml.safe_load(open(sys.argv[1]))
s = [s for s in lot["spaces"] if s["id"] == sys.argv[2]][0]
x = s["x"] + 0.25 * s["length_m"] * math.cos(s["yaw"])
y = s["y"] + 0.25 * s["length_m"] * math.sin(s["yaw"])
print(round(640 + (x - 33.0) * 15), round(417 - (y - 21.5) * 15))
PY
) || { echo "record_rviz.sh: no pixel for space $space (the Python error is above)" >&2; exit 1; }
  # Until the planner answers for the space (RViz may not have the interactive
  # markers yet on the first try): at most 8 tries.
  for try in 1 2 3 4 5 6 7 8; do
    if [[ "$select_by" == "goal" ]]; then
      xdotool mousemove 350 41 click 1
      sleep 0.5
    fi
    # Hover first: RViz's Interact tool picks the object under the mouse on motion.
    xdotool mousemove $((px - 6)) $((py - 6))
    sleep 0.5
    xdotool mousemove "$px" "$py"
    sleep 1
    xdotool mousemove $((px + 3)) $((py + 3)) sleep 0.5 click 1
    sleep 1.5
    answer=$(timeout 5 rostopic echo -n 1 /planner/status/data 2>/dev/null | head -1 || true)
    echo "record_rviz.sh: click $try ($select_by) on $space at pixel ($px, $py): planner: $answer"
    [[ "$answer" == *" to $space"* ]] && break
  done
else
  rostopic pub -1 /select_space std_msgs/String "$space" > /dev/null
fi
start=$(date +%s)
mode=""
while (( $(date +%s) - start < timeout_s )); do
  mode=$(timeout 5 rostopic echo -n 1 /cmd/mode 2>/dev/null | head -1 | tr -d '"' || true)
  [[ "$mode" == "PARKED" ]] && break
  sleep 1
done
sleep 2
kill -INT "$ffmpeg_pid"
wait "$ffmpeg_pid" || true
for t in $stills; do
  ffmpeg -loglevel error -y -ss "$t" -i "$out/rviz.mp4" -frames:v 1 "$out/still_${t}.png"
done
ffmpeg -loglevel error -y -sseof -1 -i "$out/rviz.mp4" -frames:v 1 -update 1 "$out/still_final.png"
timeout 5 rostopic echo -n 1 /planner/status/data > "$out/planner_status.txt" 2>/dev/null || true
echo "record_rviz.sh: $space: ${mode:-no mode}; planner: $(head -1 "$out/planner_status.txt"); video $out/rviz.mp4, stills: $(cd "$out" && ls still_*.png | tr '\n' ' ')"
[[ "$mode" == "PARKED" ]]
