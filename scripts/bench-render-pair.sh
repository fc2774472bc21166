#!/usr/bin/env bash
# Compares the renderer's CPU per frame of two builds (or two data directories) on this noisy 2-core VM:
# both bench_render runs go at the same time, one llvmpipe thread each, pinned to one CPU each and
# swapped every run, so that a slow phase of the VM or a slower vCPU weighs on both alike. Back to back,
# the same binary's timings swing by tens of percent minutes apart; paired, they agree far better.
#
#   scripts/bench-render-pair.sh RUNS BENCH_A DATA_A BENCH_B DATA_B [FILTER_A [FILTER_B]]
#
# BENCH_*: a bench_render binary; DATA_*: the tree whose shaders/ and assets/ it loads (DIVESIM_DATA_DIR).
# FILTER_*: Google Benchmark filters (default RenderFrame720p/0; FILTER_B defaults to FILTER_A). Prints
# each pair and the mean of B / A. Examples: this tree against a worktree of an older commit built with
# the release preset; the frame with and without the vehicle (what a part costs):
#   scripts/bench-render-pair.sh 4 /tmp/old/build/release/tests/bench/bench_render /tmp/old \
#     build/release/tests/bench/bench_render .
#   b=build/release/tests/bench/bench_render
#   scripts/bench-render-pair.sh 3 $b . $b . 'FrameWithout720p/0/' 'FrameWithout720p/6/'
set -euo pipefail
if [[ $# -lt 5 ]]; then
  sed -n '2,16p' "$0" >&2
  exit 2
fi
runs=$1 bench_a=$2 data_a=$3 bench_b=$4 data_b=$5
filter_a=${6:-RenderFrame720p/0}
filter_b=${7:-$filter_a}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cpu_ms() {  # CPU, bench, data dir, filter: the benchmark's cpu_ms_per_frame counter
  LP_NUM_THREADS=1 DIVESIM_DATA_DIR="$3" taskset -c "$1" "$2" --benchmark_filter="$4" 2>&1 |
    sed -n 's/.*cpu_ms_per_frame=\([0-9.]*\).*/\1/p' | tail -1
}
for ((i = 1; i <= runs; ++i)); do
  cpu_a=$((i % 2)) cpu_b=$((1 - i % 2))
  cpu_ms "$cpu_a" "$bench_a" "$data_a" "$filter_a" >"$out/a" &
  cpu_ms "$cpu_b" "$bench_b" "$data_b" "$filter_b" >"$out/b" &
  wait
  echo "A $(cat "$out/a") ms (cpu $cpu_a)  B $(cat "$out/b") ms (cpu $cpu_b)"
  echo "$(cat "$out/a") $(cat "$out/b")" >>"$out/pairs"
done
awk '{ r += $2 / $1; d += $2 - $1; n++ } END { printf "B / A = %.3f on average, B - A = %+.2f ms a frame\n", r / n, d / n }' "$out/pairs"
