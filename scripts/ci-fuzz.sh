#!/usr/bin/env bash
# Bounded libFuzzer runs (docs/reliability.md "Fuzzing") of the scenario, vehicle and telemetry readers: builds the
# `fuzz` preset (clang-14, ASan + UBSan) and runs each target for SECONDS (default 60), seeded from
# assets/ and tests/fuzz/corpus/<target>/ plus every saved crash. New corpus entries stay under
# build/fuzz/corpus/ between runs. A crash fails the script; copy the reported crash-* file into
# tests/fuzz/regressions/<target>/ (tests/robustness replays it in every build) and fix the cause.
# The seed is fixed (FUZZ_SEED, default 1) so that a CI failure is a finding anyone can replay with the
# same command; a longer campaign by hand can pick another (FUZZ_SEED=0: libFuzzer picks one).
# Usage: [FUZZ_SEED=N] scripts/ci-fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
seed="${FUZZ_SEED:-1}"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target fuzz_scenario fuzz_vehicle fuzz_telemetry -j 2

seeds_scenario=(assets/scenarios)
seeds_vehicle=(assets/vehicles)
seeds_telemetry=()
failed=0
for target in scenario vehicle telemetry; do
  work="build/fuzz/corpus/$target"
  crashes="build/fuzz/crashes/$target"
  mkdir -p "$work" "$crashes"
  declare -n extra="seeds_$target"
  dirs=("$work" "${extra[@]}" "tests/fuzz/corpus/$target" "tests/fuzz/regressions/$target")
  existing=()
  for d in "${dirs[@]}"; do [ -d "$d" ] && existing+=("$d"); done
  echo "ci-fuzz: fuzz_$target for $seconds s"
  if ! DIVESIM_DATA_DIR="$PWD" "build/fuzz/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -seed="$seed" -timeout=10 \
       -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" "${existing[@]}" \
       > "build/fuzz/fuzz_$target.log" 2>&1; then
    echo "ci-fuzz: fuzz_$target FOUND A CRASH (log: build/fuzz/fuzz_$target.log, input in $crashes/)" >&2
    tail -n 40 "build/fuzz/fuzz_$target.log" >&2
    failed=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build/fuzz/fuzz_$target.log" | tr '\n' ' ' || true
  echo
done
exit "$failed"
