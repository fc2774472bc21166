#!/usr/bin/env bash
# Tests the Slurm path for real on this machine: starts a throwaway single-node cluster (munged,
# slurmctld and slurmd from Debian's slurm-wlm and munge, all state in a temporary directory, on
# ports of its own), submits a sweep through submit.sh (a job array of shards plus the merge job),
# waits for both, and checks that the merged result equals a single `divesim sweep` run byte for
# byte. Stops its daemons (by their pid files) and removes the directory on exit.
#
#   scripts/slurm/test-local.sh [DIVESIM] [SWEEP.toml] [SHARDS]
#
# DIVESIM_SLURM_DIR names the folder of submit.sh and the .sbatch files (default: this one; an
# installed DiveSim has them in share/divesim/slurm).
#
# Exit status 0: passed; 1: failed; 77: cannot run here (no slurm-wlm/munge, not root) - ctest
# reports that as skipped.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
divesim=$(realpath "${1:-$root/build/release/app/divesim}")
sweep=$(realpath "${2:-$root/tests/sweep/data/small_sweep.toml}")
shards=${3:-3}

for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$tool" > /dev/null; then
    echo "test-local.sh: $tool not found (apt-get install slurm-wlm munge); skipped"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "test-local.sh: slurmd must run as root here; skipped"
  exit 77
fi
[ -x "$divesim" ] || { echo "test-local.sh: no divesim at $divesim" >&2; exit 1; }

tmp=$(mktemp -d /tmp/divesim-slurm.XXXXXX)
cleanup() {
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munged.pid"; do
    if [ -s "$pidfile" ]; then
      kill "$(cat "$pidfile")" 2> /dev/null || true
    fi
  done
  sleep 1
  rm -rf "$tmp"
}
trap cleanup EXIT

# munge: a fresh key and a private socket.
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge.key"
munged --force --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" --pid-file="$tmp/munged.pid" \
  --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed"

# Free ports above the defaults (6817/6818), so a real cluster on this host is left alone.
port=$((20000 + $$ % 20000))
node=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/work"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=divesimtest
SlurmctldHost=$node
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
$(slurmd -C | head -1) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"

wait_for() {  # wait_for SECONDS COMMAND...: until the command succeeds
  local limit=$1
  shift
  for _ in $(seq "$limit"); do
    if "$@" > /dev/null 2>&1; then return 0; fi
    sleep 1
  done
  return 1
}
if ! wait_for 60 bash -c "sinfo -h -N -o %t | grep -qx idle"; then
  echo "test-local.sh: the node did not come up" >&2
  tail -20 "$tmp/slurmctld.log" "$tmp/slurmd.log" >&2 || true
  exit 1
fi

cd "$tmp/work"
DIVESIM=$divesim "${DIVESIM_SLURM_DIR:-$here}/submit.sh" "$sweep" "$tmp/work/out" "$shards" --cpus-per-task=1 --time=10
if ! wait_for 600 bash -c '[ -z "$(squeue -h -o %i)" ]'; then
  echo "test-local.sh: the jobs did not finish" >&2
  squeue >&2 || true
  exit 1
fi
cat divesim-*.out
"$divesim" sweep "$sweep" -o "$tmp/work/single" -q > /dev/null
if ! diff -r "$tmp/work/single" "$tmp/work/out/result"; then
  echo "test-local.sh: FAILED: the merged Slurm result differs from the single run" >&2
  exit 1
fi
echo "test-local.sh: passed: $shards Slurm array tasks merged equal the single run byte for byte"
