#!/usr/bin/env bash
# The README's main job: set-up, build, then render the default dive (video, plots, telemetry) to out/default.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh release
out="${1:-out/default}"
./build/release/app/divesim render assets/scenarios/default.toml -o "$out"
echo "demo: outputs in $out"
ls -l "$out"
