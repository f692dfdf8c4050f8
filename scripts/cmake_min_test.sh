#!/usr/bin/env bash
# Builds the project (libraries, CLI, some tests) with the oldest CMake it supports,
# the one scripts/setup.sh puts at ~/.cache/autodrive/cmake-3.16.8 (Ubuntu
# 20.04's ROS platform ships 3.16), and runs a few of the tests it built.
# Usage: scripts/cmake_min_test.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
version=3.16.8
cmake_min="${AUTODRIVE_CMAKE_MIN:-$HOME/.cache/autodrive/cmake-$version}/bin/cmake"
[[ -x "$cmake_min" ]] || { echo "cmake_min_test.sh: no CMake $version at $cmake_min (run scripts/setup.sh)" >&2; exit 2; }
dir="${1:-build-cmake-min}"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$PWD"  # the release build's objects, where the flags are the same
fi
rm -rf "$dir" && mkdir -p "$dir"
"$cmake_min" --version | head -1
"$cmake_min" -S . -B "$dir" -G Ninja -DAUTODRIVE_WERROR=ON -DAUTODRIVE_REQUIRE_ALL_TESTS=ON -DAUTODRIVE_WITH_QPOASES=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DAUTODRIVE_PYTHON=$(scripts/python.sh)" "${launcher[@]}" > "$dir/configure.log" 2>&1 ||
  { cat "$dir/configure.log"; echo "cmake_min_test.sh: configure with CMake $version failed" >&2; exit 1; }
# The libraries, the CLI and the core's and the planner's unit tests (the
# consumer test installs the libraries and builds test/consumer with this CMake).
targets=(autodrive_cli)
for f in test/core/*_test.cpp test/planning/*_test.cpp; do
  m="${f#test/}"
  targets+=("test_${m%%/*}_$(basename "$f" .cpp)")
done
"$cmake_min" --build "$dir" --parallel "$(nproc)" --target "${targets[@]}" > "$dir/build.log" 2>&1 ||
  { tail -40 "$dir/build.log"; echo "cmake_min_test.sh: build with CMake $version failed" >&2; exit 1; }
# The unit tests of the core and the CLI's demo, as registered by this CMake.
(cd "$dir" && ctest --output-on-failure --parallel "$(nproc)" -R '^(core|planning)\.|^cli\.demo$|^consumer\.')
echo "cmake_min_test.sh: CMake $version configured, built and tested $dir"
