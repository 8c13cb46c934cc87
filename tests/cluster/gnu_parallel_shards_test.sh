#!/usr/bin/env bash
# A sweep run as 4 shards under GNU parallel, the docs/cluster.md command
# scaled to 2 cores, then merged: results.csv and summary.json must equal the
# unsharded run's byte for byte.
#   gnu_parallel_shards_test.sh FIVELINK SOURCE_DIR
set -euo pipefail
FIVELINK="$1"
SWEEP="$2/scenarios/sweeps/baseline_small.toml"
command -v parallel >/dev/null || { echo "GNU parallel is missing: scripts/bootstrap.sh installs it" >&2; exit 1; }
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
"$FIVELINK" sweep "$SWEEP" --out out/whole --jobs 2 --no-progress >/dev/null

N=4
parallel -j 2 --halt now,fail=1 \
  "$FIVELINK" sweep "$SWEEP" \
    --out out/mc/shard-{} --shard {}/$N --jobs 1 --resume --no-progress ::: $(seq 1 $N) >/dev/null
"$FIVELINK" merge out/mc/shard-* --out out/mc/merged >/dev/null

for k in $(seq 1 $N); do test -f out/mc/shard-$k/sweep.json; done
cmp out/mc/merged/results.csv out/whole/results.csv
cmp out/mc/merged/summary.json out/whole/summary.json
echo "4 shards under GNU parallel, merged: $(($(wc -l <out/mc/merged/results.csv) - 1)) runs, byte-identical"
