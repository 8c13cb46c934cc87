#!/usr/bin/env bash
# The whole test suite again, built with AddressSanitizer and
# UndefinedBehaviorSanitizer in build-asan/ (FIVELINK_SANITIZE=ON,
# docs/testing.md). Called by scripts/test.sh after the normal suite;
# arguments go to ctest. Needs the packages of scripts/bootstrap.sh.
# A unity build (CMAKE_UNITY_BUILD: a few sources of a target compiled as
# one) cuts the compile time of this throw-away folder by about 2.4x; it
# needs the file-local names of one target's sources to differ
# (docs/testing.md). build/ stays one object per source, for quick rebuilds.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$ROOT/build-asan"
start=$SECONDS
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DFIVELINK_SANITIZE=ON -DCMAKE_UNITY_BUILD=ON >/dev/null
cmake --build "$BUILD" -j"$(nproc)" >&2
built=$SECONDS
cd "$BUILD"
ctest --output-on-failure -j"$(nproc)" "$@"
echo "sanitize: build $((built - start)) s, tests $((SECONDS - built)) s" >&2
