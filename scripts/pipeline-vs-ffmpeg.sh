#!/usr/bin/env bash
# The renderer's speed target (engine/render/README.md "Speed") on a noisy 2-core VM: `divesim render` (render + encode) against ffmpeg alone
# encoding the same frames, alternated so that both see the same phases of the VM. The frames are recorded
# once from the pipe itself (an `ffmpeg` first in PATH that tees them to a file), so ffmpeg alone encodes
# exactly what the pipeline encoded (the two MP4s are compared byte for byte). Each pipeline run is set
# against the mean of the ffmpeg runs just before and after it.
#
#   scripts/pipeline-vs-ffmpeg.sh RUNS [DIVESIM] [TELEMETRY]
#
# DIVESIM defaults to build/release/app/divesim; TELEMETRY to a fresh `divesim run fuzzy_mrac_10m`. Needs
# ~7 GB of scratch space for the 1801 recorded frames (TMPDIR). Prints each run, then the median ratio and
# how many runs were at or under 1.3x.
set -euo pipefail
if [[ $# -lt 1 ]]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
runs=$1
divesim=$(realpath "${2:-build/release/app/divesim}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
telemetry=${3:-}
if [[ -z "$telemetry" ]]; then
  "$divesim" run fuzzy_mrac_10m -o "$work/run" >/dev/null
  telemetry=$work/run/telemetry.csv
fi
ffmpeg_bin=$(command -v ffmpeg)
mkdir "$work/tee"
printf '#!/bin/sh\ntee "%s" | "%s" "$@"\n' "$work/frames.rgbx" "$ffmpeg_bin" >"$work/tee/ffmpeg"
chmod +x "$work/tee/ffmpeg"
dive=(render --from "$telemetry" --t1 60 --speed 1 --no-plots -q)  # the 60 s dive as the README measures it
PATH="$work/tee:$PATH" "$divesim" "${dive[@]}" -o "$work/recorded"
alone() {  # the VideoWriter's options, on the recorded frames; prints the wall time [s]
  /usr/bin/time -f "%e" -o "$work/alone.time" "$ffmpeg_bin" -hide_banner -loglevel error -y -f rawvideo \
    -pix_fmt rgb0 -s 1280x720 -r 30 -i pipe:0 -an -c:v libx264 -preset veryfast -crf 20 -threads 1 \
    -pix_fmt yuv420p -fflags +bitexact -movflags +faststart -f mp4 "$work/alone.mp4" <"$work/frames.rgbx"
  cat "$work/alone.time"
}
alone >/dev/null  # reads the frames into the page cache, and checks the bytes
cmp -s "$work/alone.mp4" "$work/recorded/dive.mp4" || { echo "ffmpeg alone gave other bytes than the pipeline" >&2; exit 1; }
before=$(alone)
for ((i = 1; i <= runs; ++i)); do
  rm -rf "$work/out"
  /usr/bin/time -f "%e %U %S %M" -o "$work/render.time" "$divesim" "${dive[@]}" -o "$work/out"
  read -r wall user sys rss <"$work/render.time"
  after=$(alone)
  ratio=$(awk -v w="$wall" -v a="$before" -v b="$after" 'BEGIN { printf "%.2f", w / ((a + b) / 2) }')
  echo "ffmpeg alone $before s, render + encode $wall s (CPU $user + $sys s, peak RSS $((rss / 1000)) MB), ffmpeg alone $after s: $ratio x"
  echo "$ratio" >>"$work/ratios"
  before=$after
done
sort -n "$work/ratios" | awk '{ r[NR] = $1; if ($1 <= 1.3) ok++ }
  END { m = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
        printf "median %.2fx, %d of %d runs at or under 1.3x\n", m, ok, NR }'
