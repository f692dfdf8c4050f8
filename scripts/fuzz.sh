#!/usr/bin/env bash
# Builds the libFuzzer targets of test/fuzz (clang 14, ASan + UBSan, static
# libraries and stb_image instrumented for coverage) in build-fuzz/ and runs each
# on its seed corpus for a bounded time. Fails on any crash, leak, timeout, UB
# report or an exception other than autodrive::Error (see
# test/fuzz/fuzz_common.hpp), and on a target that did not run (no "Done N runs"
# line, or 0 runs). Each target has a fixed libFuzzer -seed, so a run mutates
# the same way each time (how far it gets in the time still depends on the
# machine's speed); a finding's input is printed in hex, as it is lost with a
# throw-away clone. Reproduce one with
#   build-fuzz/test/fuzz/fuzz_TARGET build-fuzz/findings/TARGET/crash-...
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET=20]   (CMAKE_BUILD_PARALLEL_LEVEL caps the build's jobs)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
start=$(date +%s)
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-fuzz -G Ninja "${launcher[@]}" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DAUTODRIVE_BUILD_FUZZERS=ON -DAUTODRIVE_BUILD_TESTS=OFF -DAUTODRIVE_BUILD_APPS=OFF -DAUTODRIVE_BUILD_BENCHMARKS=OFF \
  -DAUTODRIVE_BUILD_SHARED=OFF "-DAUTODRIVE_SANITIZE=address;undefined;fuzzer-no-link" >/dev/null
targets=(text_configs config_files map_image tpcap dbc can socketcand)
cmake --build build-fuzz --target "${targets[@]/#/fuzz_}"

# The first 4 KiB of a file in hex (xxd where installed, else od).
hex() {
  if command -v xxd >/dev/null; then xxd -l 4096 "$1"; else od -A x -t x1z -v -N 4096 "$1"; fi
}

work="build-fuzz/corpus"
status=0
seed=0
for t in "${targets[@]}"; do
  seed=$((seed + 1))  # fixed per target: its place in the list
  # The seeds stay read-only in the clone; new inputs go to a scratch corpus.
  # Findings of an earlier run are cleared, so that what is printed is this run's.
  out="build-fuzz/findings/$t"
  rm -rf "$out"
  mkdir -p "$work/$t" "$out"
  log="$out/log.txt"
  rc=0
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build-fuzz/test/fuzz/fuzz_$t" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -max_len=65536 -artifact_prefix="$out/" "$work/$t" "test/fuzz/corpus/$t" >"$log" 2>&1 || rc=$?
  runs=$(grep -o 'Done [0-9]* runs' "$log" | tail -1 | grep -o '[0-9]*' || true)
  if [ "$rc" -eq 0 ] && [ -n "$runs" ] && [ "$runs" -gt 0 ]; then
    echo "fuzz $t: $runs executions in ${seconds} s (seed $seed), no finding"
    continue
  fi
  status=1
  if [ "$rc" -eq 0 ]; then
    echo "fuzz $t: FAILED, did not run (seed $seed, exit 0, runs: ${runs:-no 'Done N runs' line}). End of the log:"
  else
    echo "fuzz $t: FINDING (seed $seed, exit $rc; log and input in $out/). End of the log:"
  fi
  tail -40 "$log"
  for f in "$out"/*; do
    if [ "$f" = "$log" ] || [ ! -f "$f" ]; then continue; fi
    echo "fuzz $t: input $f ($(wc -c <"$f") bytes), first 4 KiB in hex:"
    hex "$f"
  done
done
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, $(($(date +%s) - start)) s in all (build included)"
exit $status
