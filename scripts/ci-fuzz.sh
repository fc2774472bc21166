#!/usr/bin/env bash
# Bounded libFuzzer runs (docs/reliability.md "Fuzzing") of the scenario, vehicle and telemetry readers
# and of the simulation (fuzz_sim: any accepted scenario, run for a bounded time): builds the four
# targets of the `asan` preset (clang-14, ASan + UBSan, libFuzzer's coverage in every library; a
# no-op after the sanitizer build of scripts/ci.sh) and runs each target, seeded from its committed
# corpus (the shipped files of its kind, tests/fuzz/corpus/<target>/,
# tests/fuzz/regressions/<target>/). New corpus entries stay under build/asan/fuzz-corpus/ between runs. A crash fails the script, which prints the one
# command that replays it; copy the crash-* file into tests/fuzz/regressions/<target>/
# (tests/robustness replays it in every build) and fix the cause.
#
# Time: SECONDS (default 60) is the budget of one target as it was with three; the total, 3 x SECONDS,
# is shared equally by the four targets (CI passes 30: 90 s in all, 22 s per target).
# Seed: FUZZ_SEED if set (0: libFuzzer picks one), else derived from the commit (the first 8 hex digits
# of `git rev-parse HEAD`, as a number in [1, 2^31 - 1]), else 1 outside a git checkout. Every commit
# explores other mutations; a red CI prints the seed and a command that reruns with it.
# Usage: [FUZZ_SEED=N] scripts/ci-fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
targets=(scenario vehicle telemetry sim)
per_target=$((3 * seconds / ${#targets[@]}))
if [ -n "${FUZZ_SEED:-}" ]; then
  seed="$FUZZ_SEED"
  seed_from="FUZZ_SEED"
elif commit="$(git rev-parse HEAD 2>/dev/null)"; then
  seed=$((16#${commit:0:8} % 2147483647 + 1))
  seed_from="commit $commit"
else
  seed=1
  seed_from="not a git checkout"
fi
echo "ci-fuzz: seed $seed ($seed_from); ${#targets[@]} targets x $per_target s"
cmake --preset asan >/dev/null
cmake --build --preset asan --target "${targets[@]/#/fuzz_}" -j 2

seeds_scenario=(assets/scenarios)
seeds_vehicle=(assets/vehicles)
seeds_telemetry=()
seeds_sim=(assets/scenarios tests/fuzz/corpus/scenario)
failed=0
for target in "${targets[@]}"; do
  work="build/asan/fuzz-corpus/$target"
  crashes="build/asan/fuzz-crashes/$target"
  mkdir -p "$work" "$crashes"
  declare -n extra="seeds_$target"
  dirs=("$work" "${extra[@]}" "tests/fuzz/corpus/$target" "tests/fuzz/regressions/$target")
  existing=()
  for d in "${dirs[@]}"; do [ -d "$d" ] && existing+=("$d"); done
  exe="build/asan/tests/fuzz/fuzz_$target"
  log="build/asan/fuzz_$target.log"
  echo "ci-fuzz: fuzz_$target for $per_target s"
  before=$(find "$crashes" -type f | wc -l)
  if ! DIVESIM_DATA_DIR="$PWD" "$exe" -max_total_time="$per_target" -seed="$seed" -timeout=10 \
       -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" "${existing[@]}" \
       > "$log" 2>&1; then
    echo "ci-fuzz: fuzz_$target FOUND A CRASH (log: $log)" >&2
    tail -n 40 "$log" >&2
    newest=$(ls -t "$crashes"/* 2>/dev/null | head -n 1 || true)
    if [ "$(find "$crashes" -type f | wc -l)" -gt "$before" ] && [ -n "$newest" ]; then
      echo "ci-fuzz: replay it with:  DIVESIM_DATA_DIR=\$PWD $exe $newest" >&2
    fi
    echo "ci-fuzz: rerun the campaign with:  FUZZ_SEED=$seed scripts/ci-fuzz.sh $seconds" >&2
    failed=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$log" | tr '\n' ' ' || true
  echo
done
exit "$failed"
