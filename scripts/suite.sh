#!/usr/bin/env bash
# The README's main command: install, build, run the default scenario suite.
# Extra arguments go to `fivelink suite` (e.g. --out DIR).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/bootstrap.sh"
cd "$ROOT"
exec "$ROOT/build/fivelink" suite "$@"
