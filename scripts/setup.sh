#!/usr/bin/env bash
# Installs exactly the Debian 12 packages autodrive needs to build, test and run.
# Idempotent and non-interactive; needs root (or sudo). Usage: scripts/setup.sh
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # core + vehicle
  libeigen3-dev libyaml-cpp-dev
  # map + collision (image decoding, exact checks, octree obstacle layer)
  libstb-dev libfcl-dev liboctomap-dev
  # planning (OMPL's Reeds-Shepp space for the heuristic and shots; RRT* baseline)
  libompl-dev
  # control (Ipopt 3.11 with MUMPS; it needs LAPACK and BLAS to link)
  coinor-libipopt-dev liblapack-dev libblas-dev
  # command line and output
  libcli11-dev libfmt-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # formatting and static analysis (checked in .clang-format / .clang-tidy)
  clang-format clang-tidy
  # libFuzzer targets of the parsers and decoders (scripts/fuzz.sh: clang with ASan + UBSan)
  clang-14 libclang-rt-14-dev
  # the project's Python (plots, reports, cross-checks) is a virtual environment
  # of Debian's interpreter (setup_venv below)
  python3 python3-venv
  # ROS 1 (Debian's packages; no /opt/ros): roscore, roscpp, messages, tf2,
  # rostest, the catkin and colcon builds, the Python message modules for rostopic
  ros-core-dev libroscpp-dev librostest-dev python3-rostest libtf2-ros-dev catkin ros-message-generation
  ros-message-runtime libstd-msgs-dev libgeometry-msgs-dev libnav-msgs-dev libsensor-msgs-dev
  libvisualization-msgs-dev libros-rosgraph-msgs-dev rosbash python3-roslaunch python3-rospy python3-genpy
  python3-std-msgs python3-geometry-msgs python3-nav-msgs python3-sensor-msgs python3-visualization-msgs
  python3-rosgraph-msgs colcon python3-colcon-ros python3-colcon-cmake python3-colcon-package-selection
  python3-colcon-parallel-executor python3-colcon-output python3-colcon-library-path python3-colcon-metadata
  python3-colcon-recursive-crawl python3-colcon-bash
  # RViz off-screen: the recorder (scripts/record_rviz.sh) and its checks
  rviz xvfb ffmpeg xdotool libinteractive-markers-dev
  # the nodes' /diagnostics and the MPC weights at run time (dynamic_reconfigure)
  libdiagnostic-updater-dev libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  python3-rosdep2 python3-tf2-ros python3-interactive-markers python3-diagnostic-updater librviz-dev
  libdynamicedt3d-dev
  # one-node Slurm for the cluster sweep's test (scripts/slurm_local.sh)
  slurmctld slurmd slurm-client munge
)

# The project's Python: one virtual environment made from Debian's interpreter
# (never the first python3 on PATH) with every package pinned in
# scripts/requirements.txt: matplotlib for the plots and report figures, and
# CasADi, cantools and python-can for the cross-checks, and qpOASES (a C++
# library packaged for PyPI by cmeel: the MPC's second QP backend, which
# CMake finds under the environment's cmeel.prefix). It lives outside the
# clone so that repeated runs on one machine reuse it; it is made anew when the
# pins or the interpreter change (a stamp holds the hash of both).
# AUTODRIVE_VENV overrides the place; scripts/python.sh prints the interpreter.
VENV="${AUTODRIVE_VENV:-$HOME/.cache/autodrive/venv}"
REQUIREMENTS="$(cd "$(dirname "$0")" && pwd)/requirements.txt"
# Where qpOASES is (CMakeLists.txt looks there); fails when it is not.
qpoases_config() {
  local config
  config=$(ls "$VENV"/lib/python3*/site-packages/cmeel.prefix/lib/cmake/qpOASES/qpOASESConfig.cmake 2>/dev/null | head -1)
  if [[ -z "$config" ]]; then
    echo "setup: qpOASES (cmeel-qpoases) is not in $VENV" >&2
    exit 2
  fi
  echo "setup: qpOASES at $(dirname "$config")"
}
setup_venv() {
  local stamp want
  want="$( (sha256sum "$REQUIREMENTS" | cut -d' ' -f1; /usr/bin/python3 --version) | sha256sum | cut -d' ' -f1)"
  stamp="$VENV/.autodrive-stamp"
  if [[ -x "$VENV/bin/python" && -f "$stamp" && "$(cat "$stamp")" == "$want" ]] &&
    "$VENV/bin/python" -c "import matplotlib, numpy, yaml, casadi, cantools, can" 2>/dev/null; then
    echo "setup: Python environment ready at $VENV"
    qpoases_config
    return
  fi
  if [[ -e "$VENV" && ! -f "$VENV/pyvenv.cfg" ]]; then
    echo "setup: $VENV exists and is not a virtual environment; not replacing it (set AUTODRIVE_VENV)" >&2
    exit 2
  fi
  echo "setup: making the Python environment at $VENV (scripts/requirements.txt)"
  rm -rf "$VENV"
  /usr/bin/python3 -m venv "$VENV"
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check --no-deps -r "$REQUIREMENTS"
  "$VENV/bin/python" -m pip check
  "$VENV/bin/python" -c "import matplotlib, numpy, yaml, casadi, cantools, can"
  qpoases_config
  echo "$want" > "$stamp"
}

# The oldest CMake the project supports (cmake_minimum_required), from PyPI
# into its own environment (never on PATH): scripts/cmake_min_test.sh builds with it.
CMAKE_MIN_VERSION=3.16.8
CMAKE_MIN="${AUTODRIVE_CMAKE_MIN:-$HOME/.cache/autodrive/cmake-$CMAKE_MIN_VERSION}"
setup_cmake_min() {
  if [[ -x "$CMAKE_MIN/bin/cmake" ]] && "$CMAKE_MIN/bin/cmake" --version | grep -q "version $CMAKE_MIN_VERSION$"; then
    echo "setup: CMake $CMAKE_MIN_VERSION ready at $CMAKE_MIN"
    return
  fi
  echo "setup: CMake $CMAKE_MIN_VERSION (PyPI) into $CMAKE_MIN"
  rm -rf "$CMAKE_MIN"
  /usr/bin/python3 -m venv "$CMAKE_MIN"
  "$CMAKE_MIN/bin/python" -m pip install -q --disable-pip-version-check "cmake==$CMAKE_MIN_VERSION"
  "$CMAKE_MIN/bin/cmake" --version | head -1
}

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
else
  echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
setup_venv
setup_cmake_min
echo "setup: done"
