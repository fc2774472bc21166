#!/usr/bin/env bash
# One shard of a DiveSim Monte Carlo sweep per task of a Slurm job array (docs/sweeps.md, "On a
# cluster"). Task K of an array of N tasks runs shard K/N (the runs i with i % N == K - 1) on the
# task's CPUs and writes OUT/shard-K; `divesim sweep merge OUT/shard-* -o OUT/result` then gives
# exactly the bytes of a single-machine run.
#
#   sbatch --array=1-16 scripts/slurm/sweep.sbatch assets/sweeps/uncertainty.toml out/uncertainty
#   scripts/slurm/submit.sh assets/sweeps/uncertainty.toml out/uncertainty 16     # array + merge job
#
# The array must be N consecutive indices (1-16, or 0-15; a throttle such as 1-16%4 is fine, a step
# such as 1-16:2 is not). DIVESIM names the executable (default: divesim on PATH); OUT must be on a
# file system every node sees.
#SBATCH --job-name=divesim-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=divesim-sweep-%A_%a.out
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch --array=1-N $0 SWEEP.toml OUT_DIR" >&2
  exit 2
fi
sweep=$1
out=$2
: "${SLURM_ARRAY_TASK_ID:?not a job-array task: submit with sbatch --array=1-N}"
n=${SLURM_ARRAY_TASK_COUNT:?}
k=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1))
mkdir -p "$out"
exec "${DIVESIM:-divesim}" sweep "$sweep" --shard "$k/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" -o "$out/shard-$k" -q
