#!/usr/bin/env bash
# Builds the libFuzzer targets of test/fuzz (clang 14, ASan + UBSan, static
# libraries instrumented for coverage) in build-fuzz/ and runs each on its seed
# corpus for a bounded time. Fails on any crash, leak, timeout, UB report or an
# exception other than autodrive::Error (see test/fuzz/fuzz_common.hpp).
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET=20]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-fuzz -G Ninja "${launcher[@]}" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DAUTODRIVE_BUILD_FUZZERS=ON -DAUTODRIVE_BUILD_TESTS=OFF -DAUTODRIVE_BUILD_APPS=OFF -DAUTODRIVE_BUILD_BENCHMARKS=OFF \
  -DAUTODRIVE_BUILD_SHARED=OFF "-DAUTODRIVE_SANITIZE=address;undefined;fuzzer-no-link" >/dev/null
targets=(text_configs config_files map_image tpcap dbc can)
cmake --build build-fuzz --target "${targets[@]/#/fuzz_}"

work="build-fuzz/corpus"
status=0
for t in "${targets[@]}"; do
  # The seeds stay read-only in the clone; new inputs go to a scratch corpus.
  mkdir -p "$work/$t" "build-fuzz/findings/$t"
  log="build-fuzz/findings/$t/log.txt"
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build-fuzz/test/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
    -artifact_prefix="build-fuzz/findings/$t/" "$work/$t" "test/fuzz/corpus/$t" >"$log" 2>&1; then
    runs=$(grep -o 'Done [0-9]* runs' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
    echo "fuzz $t: $runs executions in ${seconds} s, no finding"
  else
    echo "fuzz $t: FINDING (log and input in build-fuzz/findings/$t/):"
    tail -40 "$log"
    status=1
  fi
done
exit $status
