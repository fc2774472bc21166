#!/usr/bin/env bash
# Merges the shards of a DiveSim sweep written by sweep.sbatch into OUT/result (docs/sweeps.md).
# Submitted by submit.sh with --dependency=afterok on the array, so it runs only when every shard
# succeeded; divesim refuses a merge with a shard missing, doubled or from another sweep.
#
#   sbatch --dependency=afterok:JOBID scripts/slurm/merge.sbatch out/uncertainty
#SBATCH --job-name=divesim-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:15:00
#SBATCH --output=divesim-merge-%j.out
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: sbatch $0 OUT_DIR" >&2
  exit 2
fi
out=$1
shopt -s nullglob
shards=("$out"/shard-*)
if [ ${#shards[@]} -eq 0 ]; then
  echo "merge.sbatch: no $out/shard-* directories" >&2
  exit 2
fi
exec "${DIVESIM:-divesim}" sweep merge "${shards[@]}" -o "$out/result"
