#!/usr/bin/env bash
# Brings up a single-node Slurm on this machine and runs a sweep through it the
# way docs/cluster.md shows: a job array of shards, then a merge job that
# depends on it. Checks the merged results.csv and summary.json against an
# unsharded run, byte for byte, and shuts every daemon it started down again
# (also on failure).
#
#   bash scripts/slurm_selftest.sh [BUILD_DIR] [SWEEP_FILE]
#
# Needs root: installs slurm-wlm and munge (Debian) when they are missing,
# with service start-up blocked during the install. Nothing is configured
# system-wide: munged and the Slurm daemons run from a private folder
# (key, socket, slurm.conf, state, logs) on localhost only, started by hand
# (no systemd), on a random pair of ports above 20000 (two copies may run at
# once). Exits 77 (skipped) when not root.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$(cd "${1:-$ROOT/build}" && pwd)"
SWEEP="${2:-$ROOT/scenarios/sweeps/muwu_mismatch_mc.toml}"
SHARDS=4
TIMEOUT_S=900
say() { echo "slurm_selftest: $*" >&2; }

if [[ $(id -u) -ne 0 ]]; then
  say "skipped: needs root (installs slurm-wlm and munge, starts munged, slurmctld and slurmd)"
  exit 77
fi
[[ -x "$BUILD/fivelink" ]] || { say "no $BUILD/fivelink: build first"; exit 1; }

# --- install -----------------------------------------------------------------
need=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if ((${#need[@]})); then
  say "installing ${need[*]}"
  t0=$SECONDS
  # Keep the packages' init scripts from starting system-wide daemons.
  policy=/usr/sbin/policy-rc.d
  made_policy=0
  if [[ ! -e $policy ]]; then
    printf '#!/bin/sh\nexit 101\n' >"$policy" && chmod 755 "$policy" && made_policy=1
  fi
  install() {
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      -o DPkg::Lock::Timeout=300 "${need[@]}" >&2
  }
  install || { apt-get update -qq && install; } || { ((made_policy)) && rm -f "$policy"; exit 1; }
  ((made_policy)) && rm -f "$policy"
  say "installed in $((SECONDS - t0)) s"
fi
say "slurm-wlm $(dpkg-query -W -f='${Version}' slurm-wlm), munge $(dpkg-query -W -f='${Version}' munge)"

# --- private daemons -----------------------------------------------------------
WORK="$(mktemp -d /tmp/fivelink-slurm.XXXXXX)"
chmod 700 "$WORK"
mkdir -p "$WORK"/{munge,state,spool,logs,run}
pids=()
cleanup() {
  local rc=$?
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if ((rc != 0)); then
    say "FAILED (exit $rc); daemon logs:"
    tail -n 20 "$WORK"/run/*.log "$WORK"/work/logs/* 2>/dev/null >&2 || true
  fi
  say "daemons stopped; work folder $WORK"
  ((rc == 0)) && rm -rf "$WORK"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

dd if=/dev/urandom of="$WORK/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$WORK/munge/munge.key"
SOCKET="$WORK/munge/munge.socket"
munged --foreground --force --socket="$SOCKET" --key-file="$WORK/munge/munge.key" \
  --pid-file="$WORK/run/munged.pid" --log-file="$WORK/run/munged.log" \
  --seed-file="$WORK/munge/munged.seed" 2>>"$WORK/run/munged.log" &
pids+=($!)
for _ in $(seq 50); do [[ -S $SOCKET ]] && break; sleep 0.1; done
munge --socket="$SOCKET" -n </dev/null | unmunge --socket="$SOCKET" >/dev/null
say "munged up (pid ${pids[0]})"

HOST="$(hostname -s)"
PORT=$((20000 + RANDOM % 20000 * 2))
CPUS="$(nproc)"
MEM_MB=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 9 / 10 ))
export SLURM_CONF="$WORK/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=fivelink-selftest
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
AuthType=auth/munge
AuthInfo=socket=$SOCKET
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool/%n
SlurmctldPidFile=$WORK/run/slurmctld.pid
SlurmdPidFile=$WORK/run/slurmd.pid
SlurmctldLogFile=$WORK/run/slurmctld.log
SlurmdLogFile=$WORK/run/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=local Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -f "$SLURM_CONF" 2>>"$WORK/run/slurmctld.log" &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$HOST" 2>>"$WORK/run/slurmd.log" &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 0.2
done
sinfo -h -o '%T' | grep -qE '^(idle|mixed|allocated)' || { say "the node did not come up: $(sinfo -h 2>&1)"; exit 1; }
say "slurmctld and slurmd up: $(sinfo -h -o '%P %D nodes %c CPUs %T')"

# --- the sweep, as docs/cluster.md shows it ----------------------------------
# A folder that looks like the repository (build/, scenarios/) so that the
# commands below are the documented ones, paths and all.
mkdir -p "$WORK/work"
cd "$WORK/work"
ln -s "$BUILD" build
ln -s "$(dirname "$(dirname "$SWEEP")")" scenarios
SWEEP_REL="scenarios/sweeps/$(basename "$SWEEP")"
mkdir -p logs
cat >sweep.sbatch <<EOF
#!/bin/bash
#SBATCH --job-name=fivelink-sweep
#SBATCH --array=1-$SHARDS            # N = $SHARDS shards
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=logs/%x-%A_%a.out
set -euo pipefail
N=$SHARDS                              # the shard count, also when one task is resubmitted
K=\${SLURM_ARRAY_TASK_ID}
./build/fivelink sweep $SWEEP_REL \\
  --out "out/mc/shard-\${K}" --shard "\${K}/\${N}" --jobs "\${SLURM_CPUS_PER_TASK}" --resume
EOF
# Waits until the jobs have left the queue; a merge whose dependency failed
# would wait forever, so it fails at once.
waitFor() {
  local t0=$SECONDS
  while [[ -n "$(squeue -h -j "$1,$2" 2>/dev/null)" ]]; do
    if squeue -h -j "$2" -o '%r' 2>/dev/null | grep -q DependencyNeverSatisfied; then
      say "job $1 failed, so merge job $2 can never run:"; tail -n 5 logs/* >&2; exit 1
    fi
    ((SECONDS - t0 < TIMEOUT_S)) || { say "jobs still queued after $TIMEOUT_S s"; squeue >&2; exit 1; }
    sleep 1
  done
}
t0=$SECONDS
jid=$(sbatch --parsable sweep.sbatch)
mid=$(sbatch --parsable --dependency=afterok:${jid} --output=logs/merge-%j.out --wrap \
  './build/fivelink merge out/mc/shard-* --out out/mc/merged')
say "submitted array job $jid ($SHARDS tasks) and merge job $mid (afterok:$jid)"

# Meanwhile, the reference: the unsharded sweep on this machine.
"$BUILD/fivelink" sweep "$SWEEP" --out "$WORK/work/out/whole" --jobs 1 --no-progress >/dev/null

waitFor "$jid" "$mid"
say "jobs left the queue after $((SECONDS - t0)) s"
state=$(scontrol -o show job "$mid" 2>/dev/null | grep -o 'JobState=[A-Z]*' || true)
[[ $state == JobState=COMPLETED ]] || { say "merge job $mid: ${state:-unknown state}"; cat logs/* >&2; exit 1; }
for k in $(seq 1 $SHARDS); do
  [[ -f "out/mc/shard-$k/sweep.json" ]] || { say "shard $k has no sweep.json"; cat logs/* >&2; exit 1; }
done
cmp out/mc/merged/results.csv out/whole/results.csv
cmp out/mc/merged/summary.json out/whole/summary.json
rows=$(($(wc -l <out/mc/merged/results.csv) - 1))
say "$SHARDS array tasks + dependent merge: merged results.csv ($rows runs) and summary.json are byte-identical to the unsharded run"

# A lost shard is rerun alone, as docs/cluster.md says (sbatch --array=K),
# and the merge repeated.
rm -rf out/mc/shard-2 out/mc/merged
jid=$(sbatch --parsable --array=2 sweep.sbatch)
mid=$(sbatch --parsable --dependency=afterok:${jid} --output=logs/merge-%j.out --wrap \
  './build/fivelink merge out/mc/shard-* --out out/mc/merged')
waitFor "$jid" "$mid"
cmp out/mc/merged/results.csv out/whole/results.csv
say "PASS: shard 2 rerun alone (sbatch --array=2) and merged again: byte-identical"
