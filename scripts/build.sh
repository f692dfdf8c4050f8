#!/usr/bin/env bash
# Configures and builds autodrive. Usage: scripts/build.sh [release|asan]
#   release  -> build/         (RelWithDebInfo)
#   asan     -> build-asan/    (Debug-ish -O1 with AddressSanitizer + UBSan)
# Uses ccache when present. Extra CMake arguments may follow the flavour.
set -euo pipefail
cd "$(dirname "$0")/.."

flavour="${1:-release}"
shift || true
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths under the clone are hashed relative to the build folder, so that a
  # second build folder (or a fresh clone elsewhere) reuses the cache.
  export CCACHE_BASEDIR="$PWD"
fi

case "$flavour" in
  release)
    dir=build
    args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
    ;;
  asan)
    dir=build-asan
    args=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g" "-DAUTODRIVE_SANITIZE=address;undefined")
    ;;
  *)
    echo "usage: $0 [release|asan] [cmake args...]" >&2
    exit 2
    ;;
esac

# The project's Python (scripts/python.sh), recorded in the build; every test's
# prerequisite must be there (configure fails otherwise, instead of leaving
# tests out).
cmake -S . -B "$dir" -G Ninja -DAUTODRIVE_WERROR=ON -DAUTODRIVE_REQUIRE_ALL_TESTS=ON -DAUTODRIVE_WITH_QPOASES=ON \
  "-DAUTODRIVE_PYTHON=$(scripts/python.sh)" "${launcher[@]}" "${args[@]}" "$@"
cmake --build "$dir" --parallel "$(nproc)"
