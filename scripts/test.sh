#!/usr/bin/env bash
# The README's test command: set-up, build, and the whole ctest suite (release preset).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh release
ctest --preset release "$@"
