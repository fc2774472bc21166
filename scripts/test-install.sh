#!/usr/bin/env bash
# Checks DiveSim as a user installs it: `cmake --install` into a temporary prefix, then a COPY of that
# prefix alone (the staged prefix removed) used from an unrelated working directory with no
# DIVESIM_DATA_DIR: scenarios, run of a shipped scenario, a user's own scenario next to them that
# names a shipped vehicle, render, sweep, and the Slurm job array through the installed submit.sh
# (when slurm-wlm and root are available). strace proves no file of the source or build tree is
# opened. Then `cpack -G DEB` and the package's contents and dependencies.
#
#   scripts/test-install.sh [BUILD_DIR]     (default build/release; needs a complete build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath "${1:-$root/build/release}")
tmp=$(mktemp -d /tmp/divesim-install.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "test-install: FAILED: $*" >&2; exit 1; }
check() { echo "test-install: $*"; }

cmake --install "$build" --prefix "$tmp/stage" > "$tmp/install.log"
cp -a "$tmp/stage" "$tmp/prefix"
rm -rf "$tmp/stage"
prefix=$tmp/prefix
for f in bin/divesim lib/divesim/divesim-graphics.so share/divesim/assets/scenarios/default.toml share/divesim/assets/vehicles/infante.toml \
         share/divesim/shaders share/man/man1/divesim.1 share/doc/divesim/README.md share/divesim/slurm/submit.sh; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done
check "installed files present under the prefix"

work=$tmp/user-project
mkdir -p "$work"
cd "$work"
unset DIVESIM_DATA_DIR
export PATH="$prefix/bin:$PATH"
[ "$(command -v divesim)" = "$prefix/bin/divesim" ] || fail "divesim on PATH is not the installed one"

# Every file the installed program opens must come from the prefix, the user's folder or the system.
traced() {
  strace -f -qq -e trace=open,openat,stat,newfstatat,access,execve -o "$tmp/strace.log" "$@"
  if grep -F -e "\"$root/" -e "\"$build/" "$tmp/strace.log" | grep -v -F "\"$prefix/" | head -5 | grep -q .; then
    grep -F -e "\"$root/" -e "\"$build/" "$tmp/strace.log" | head -5 >&2
    fail "'$*' opened files of the source or build tree"
  fi
}

traced divesim scenarios > scenarios.txt
grep -q "^default" scenarios.txt || fail "divesim scenarios does not list default"
check "divesim scenarios: $(wc -l < scenarios.txt) lines"

traced divesim run default -o out -q > run.txt
for f in telemetry.csv scenario.toml metrics.json; do [ -s "out/$f" ] || fail "divesim run wrote no out/$f"; done
grep -q '^# complete: true' out/telemetry.csv || fail "the run did not complete"
check "divesim run default -o out: $(($(wc -l < out/telemetry.csv))) telemetry lines"

# A user's scenario in their own folder, naming the shipped vehicle by its data path.
sed -e 's/^name = .*/name = "my_dive"/' "$prefix/share/divesim/assets/scenarios/neutral_hold.toml" > my_dive.toml
grep -q '^file = "vehicles/infante.toml"' my_dive.toml || fail "neutral_hold.toml no longer names vehicles/infante.toml"
sed -i 's/^duration_s = .*/duration_s = 20/' my_dive.toml
traced divesim run my_dive.toml -o mine -q > /dev/null
grep -q '^# scenario: my_dive' mine/telemetry.csv || fail "the user's scenario did not run"
grep -q "^file = \"$prefix/share/divesim/assets/vehicles/infante.toml\"" mine/scenario.toml ||
  fail "the user's scenario did not resolve the shipped vehicle in the prefix"
check "a user's scenario file naming vehicles/infante.toml runs"

traced divesim render my_dive.toml -o video --t1 2 --size 160x90 --no-plots -q
[ -s video/dive.mp4 ] || fail "divesim render wrote no dive.mp4"
[ -s video/metrics.json ] || fail "divesim render wrote no metrics.json"
check "divesim render: video/dive.mp4 $(stat -c %s video/dive.mp4) bytes"

cp "$root/tests/sweep/data/small_sweep.toml" my_sweep.toml
cp "$root/tests/sweep/data/small_base.toml" small_base.toml
traced divesim sweep my_sweep.toml -o sweep -q > /dev/null
[ -s sweep/summary.json ] || fail "divesim sweep wrote no summary.json"
check "divesim sweep my_sweep.toml: $(($(wc -l < sweep/runs.csv) - 1)) runs"

# The Python module (DIVESIM_PYTHON builds), imported by Debian's python3 from the prefix alone.
pydir="$prefix/lib/python3/dist-packages"
if grep -q '^DIVESIM_PYTHON:BOOL=ON' "$build/CMakeCache.txt" && [ -d "$build/python/divesim" ]; then
  [ -f "$pydir/divesim/__init__.py" ] || fail "the install has no $pydir/divesim"
  PYTHONPATH="$pydir" traced /usr/bin/python3 -c "
import divesim
assert divesim.__file__.startswith('$pydir/'), divesim.__file__
r = divesim.run('default')
assert r.completed and abs(r.metrics['t90_s'] - 323.2) < 1, r.metrics['t90_s']
sc = divesim.load_scenario('my_dive.toml')
assert sc.vehicle['file'] == '$prefix/share/divesim/assets/vehicles/infante.toml', sc.vehicle
" || fail "the installed Python module"
  check "the Python module from $pydir runs default and the user's scenario"
fi

if [ "$(id -u)" -eq 0 ] && command -v slurmctld > /dev/null && command -v munged > /dev/null; then
  DIVESIM_SLURM_DIR="$prefix/share/divesim/slurm" bash "$root/scripts/slurm/test-local.sh" \
    "$prefix/bin/divesim" my_sweep.toml 2 > "$tmp/slurm.log" 2>&1 || { cat "$tmp/slurm.log" >&2; fail "the Slurm job array"; }
  check "Slurm job array through the installed submit.sh: merged result equals a single run"
elif [ "${CI:-}" = "true" ]; then
  fail "CI must run the Slurm check (root, slurm-wlm and munge)"
else
  check "Slurm check skipped: needs root, slurm-wlm and munge"
fi

cd "$build"
rm -f divesim_*.deb
cpack -G DEB > "$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log" >&2; fail "cpack -G DEB"; }
deb=$(ls "$build"/divesim_*.deb)
dpkg-deb --info "$deb" > "$tmp/info.txt"
dpkg-deb --contents "$deb" > "$tmp/contents.txt"
grep -q '^ Package: divesim$' "$tmp/info.txt" || fail "the package is not called divesim"
depends=$(sed -n 's/^ Depends: //p' "$tmp/info.txt")
for dep in libbullet fuzzylite libc6 libstdc++6 fonts-dejavu-core ffmpeg; do
  grep -q "$dep" <<< "$depends" || fail "Depends lacks $dep: $depends"
done
for f in ./usr/bin/divesim ./usr/lib/divesim/divesim-graphics.so ./usr/share/divesim/assets/scenarios/default.toml ./usr/share/man/man1/divesim.1 \
         ./usr/share/divesim/slurm/submit.sh; do
  grep -q " $f" "$tmp/contents.txt" || fail "the package lacks $f"
done
if [ -d "$build/python/divesim" ]; then
  grep -q " ./usr/lib/python3/dist-packages/divesim/__init__.py" "$tmp/contents.txt" ||
    fail "the package lacks the Python module in /usr/lib/python3/dist-packages/divesim"
fi
check "$(basename "$deb"): $(wc -l < "$tmp/contents.txt") entries; Depends: $depends"
echo "test-install: passed"
