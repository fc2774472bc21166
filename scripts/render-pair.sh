#!/usr/bin/env bash
# Compares two divesim builds on a whole `divesim render` (simulation, figures, frames and x264) on this
# noisy 2-core VM: both run at the same time, each pinned with its ffmpeg to one CPU and swapped every
# run, so a slow phase of the VM or a slower vCPU weighs on both alike (scripts/bench-render-pair.sh does
# the same for bench_render). Pinned, a run's wall time is its total CPU: what the change saves, not how
# the two cores would share it.
#
#   scripts/render-pair.sh RUNS DIVESIM_A DIVESIM_B RENDER_ARGS...
#
# Prints each pair and the mean of B / A. Example (the README's main job, an older build against this one):
#   scripts/render-pair.sh 2 /tmp/old/build/release/app/divesim build/release/app/divesim fuzzy_mrac_10m
set -euo pipefail
if [[ $# -lt 4 ]]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
runs=$1 divesim_a=$2 divesim_b=$3
shift 3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
wall_s() {  # CPU, divesim, output dir, render args...: the run's wall time [s]
  local cpu=$1 bin=$2 dir=$3
  shift 3
  /usr/bin/time -f "%e" -o "$dir.time" taskset -c "$cpu" "$bin" render "$@" -o "$dir" -q >/dev/null
  cat "$dir.time"
}
for ((i = 1; i <= runs; ++i)); do
  cpu_a=$((i % 2)) cpu_b=$((1 - i % 2))
  rm -rf "$out/a" "$out/b"
  wall_s "$cpu_a" "$divesim_a" "$out/a" "$@" >"$out/wall_a" &
  wall_s "$cpu_b" "$divesim_b" "$out/b" "$@" >"$out/wall_b" &
  wait
  echo "A $(cat "$out/wall_a") s (cpu $cpu_a)  B $(cat "$out/wall_b") s (cpu $cpu_b)"
  echo "$(cat "$out/wall_a") $(cat "$out/wall_b")" >>"$out/pairs"
done
awk '{ r += $2 / $1; n++ } END { printf "B / A = %.3f on average\n", r / n }' "$out/pairs"
