#!/usr/bin/env bash
# The README's test command: install, build, run the whole test suite; then
# the suite again under ASan + UBSan (scripts/sanitize.sh, build-asan/) and
# each fuzz target for a short fixed time (scripts/fuzz.sh, build-fuzz/).
# Arguments go to both ctest runs. docs/testing.md.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/bootstrap.sh"
(cd "$ROOT/build" && ctest --output-on-failure -j"$(nproc)" "$@")
bash "$ROOT/scripts/sanitize.sh" "$@"
bash "$ROOT/scripts/fuzz.sh"
