#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/*_fuzzer.cc) with clang in build-fuzz/
# and runs each for a fixed time (FIVELINK_FUZZ_SECONDS, default 25) on the
# seed corpus scenarios/ and models/. A crash, a leak, undefined behaviour,
# an input slower than 10 s or an RSS above 2 GB fails; the input is left in
# build-fuzz/artifacts/. Fix the reader, then keep the input as a regression
# in tests/fuzz/<target>/ (replayed by the CTest fuzz_replay_<target>).
# Called by scripts/test.sh; docs/testing.md. Built as a unity build, like
# scripts/sanitize.sh.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$ROOT/build-fuzz"
SECS="${FIVELINK_FUZZ_SECONDS:-25}"
start=$SECONDS
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DFIVELINK_FUZZ=ON -DCMAKE_UNITY_BUILD=ON -DBUILD_TESTING=OFF \
  -DFIVELINK_PYTHON=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$BUILD" -j"$(nproc)" --target fivelink_fuzzers >&2
echo "fuzz: build $((SECONDS - start)) s" >&2
mkdir -p "$BUILD/artifacts"
failed=()
for src in "$ROOT"/fuzz/*_fuzzer.cc; do
  name="$(basename "$src" .cc)"
  corpus="$BUILD/corpus/$name"  # new inputs go to the first folder, not to the seeds
  mkdir -p "$corpus"
  log="$BUILD/$name.log"
  if "$BUILD/$name" -max_total_time="$SECS" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$BUILD/artifacts/$name-" "$corpus" "$ROOT/scenarios" "$ROOT/models" >"$log" 2>&1; then
    runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")"
    echo "fuzz: $name: ${runs:-?} executions in ${SECS} s, no crash" >&2
  else
    tail -n 40 "$log" >&2
    echo "fuzz: $name FAILED (log $log, input in $BUILD/artifacts/)" >&2
    failed+=("$name")
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: failed: ${failed[*]}" >&2
  exit 1
fi
