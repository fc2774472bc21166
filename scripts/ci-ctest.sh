#!/usr/bin/env bash
# Runs one preset's ctest suite with its results in build/PRESET/Testing/ctest-results.xml (JUnit),
# then the test census on them (scripts/ci-test-census.sh); fails when either fails. The census
# runs after a failing suite too, so the per-label counts are always printed.
#   scripts/ci-ctest.sh PRESET [ctest arguments: a selection makes the census count only what ran]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:?usage: ci-ctest.sh PRESET [ctest arguments]}"
shift
junit="$PWD/build/$preset/Testing/ctest-results.xml"
mkdir -p "$(dirname "$junit")"
rm -f "$junit"  # never census a previous run
status=0
ctest --preset "$preset" --output-junit "$junit" "$@" || status=$?
census=(bash scripts/ci-test-census.sh)
[ $# -eq 0 ] || census+=(--partial)
"${census[@]}" "$preset" "$junit" || status=1
exit "$status"
