#!/usr/bin/env bash
# Regenerates the snapshot goldens (tests/snapshot/golden) on purpose, after a change to the physics, a
# controller, a scenario or the renderer that is meant to move them. Builds only the generator.
#
#   scripts/update-goldens.sh                 every shipped scenario; removes goldens of deleted ones
#   scripts/update-goldens.sh NAME [NAME...]  only these scenarios
#
# DIVESIM_BUILD_DIR picks the build tree (default build/release, configured with the release preset if
# it does not exist yet). Review `git diff --stat tests/snapshot/golden` and the frames before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${DIVESIM_BUILD_DIR:-build/release}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  if [[ "$build" == "build/release" ]]; then
    cmake --preset release >/dev/null
  else
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
fi
cmake --build "$build" --target divesim_update_goldens -j "${DIVESIM_JOBS:-2}"
DIVESIM_DATA_DIR="$PWD" "$build/tests/snapshot/divesim_update_goldens" "$@"
