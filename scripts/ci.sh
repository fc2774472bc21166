#!/usr/bin/env bash
# Full CI (`.ci/run`; docs/reliability.md): set-up, the format check (scripts/format.sh --check), the README's
# test command (set-up, release build, the whole suite), the whole suite again under AddressSanitizer +
# UndefinedBehaviorSanitizer (clang), and bounded fuzz runs. After each suite the test census
# (scripts/ci-test-census.sh) prints the tests run per label and fails on a test skipped, not run or
# not registered.
# Each stage prints its wall time; docs/reliability.md ("Sanitizers and CI") has the measured budget.
# Usage: scripts/ci.sh [FUZZ_SECONDS, default 60: scripts/ci-fuzz.sh shares 3 x FUZZ_SECONDS among its four targets]
set -euo pipefail
cd "$(dirname "$0")/.."
# CI mode: a missing xvfb-run is a configure error (tests/CMakeLists.txt) and the test census lets no
# test be skipped (scripts/ci-test-census.sh).
export CI=true
fuzz_seconds="${1:-60}"
stage() { local name="$1"; shift; local t0=$SECONDS; "$@"; echo "ci: $name took $((SECONDS - t0)) s"; }

stage "set-up" bash scripts/setup-debian.sh
stage "format check" bash scripts/format.sh --check
stage "release build and tests (scripts/test.sh)" bash scripts/test.sh
# Leaks are reported too (the asan test preset suppresses only leaks inside Mesa, LLVM and X: tests/sanitizers/lsan.supp);
# a UB report or an ASan error fails the test that hit it.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
stage "asan build" bash scripts/build.sh asan
stage "asan tests" bash scripts/ci-ctest.sh asan
stage fuzz bash scripts/ci-fuzz.sh "$fuzz_seconds"
echo "ci: all stages passed in $SECONDS s"
