#!/usr/bin/env bash
# The README's test command: install, build, run the whole test suite.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/bootstrap.sh"
cd "$ROOT/build"
ctest --output-on-failure -j"$(nproc)" "$@"
