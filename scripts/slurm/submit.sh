#!/usr/bin/env bash
# Submits a DiveSim sweep as a Slurm job array of N shards plus a merge job that waits for all of
# them (docs/sweeps.md). Prints the two job ids. Extra arguments go to both sbatch calls
# (e.g. --partition=short --account=proj).
#
#   scripts/slurm/submit.sh assets/sweeps/uncertainty.toml out/uncertainty 16 [sbatch options...]
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 SWEEP.toml OUT_DIR SHARDS [sbatch options...]" >&2
  exit 2
fi
sweep=$1
out=$2
shards=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
case $shards in
  '' | *[!0-9]* | 0) echo "submit.sh: SHARDS must be a positive integer, got '$shards'" >&2; exit 2 ;;
esac
mkdir -p "$out"
array=$(sbatch --parsable "$@" --array="1-$shards" --chdir="$PWD" "$here/sweep.sbatch" "$sweep" "$out")
array=${array%%;*}  # "jobid;cluster" on federated clusters
merge=$(sbatch --parsable "$@" --dependency="afterok:$array" --chdir="$PWD" "$here/merge.sbatch" "$out")
echo "array job $array ($shards shards), merge job ${merge%%;*}: result in $out/result"
