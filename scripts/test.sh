#!/usr/bin/env bash
# The README's test command: set-up, build, the whole ctest suite (release preset), then the test
# census (scripts/ci-test-census.sh): tests run per label, "N passed, N failed", and a failure when a
# test was skipped, not run or not registered. Arguments go to ctest (e.g. -L unit); with a
# selection the census only counts what ran.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh release
bash scripts/ci-ctest.sh release "$@"
