#!/usr/bin/env bash
# REMUS 100 in Fossen's MSS against DiveSim, as processes, on this machine: MSS's remus100.m through
# the reference driver that made tests/data/remus100/ref1 (drivers_mss_openloop.m: RK4 at h = 0.02 s,
# the fins' and propeller's lags, no output file), and `divesim run` of remus_ref1_openloop at the
# same step and length (a temporary copy with step_s = 0.02 and duration_s = TF; the RK4 plant, its
# telemetry, metrics and scenario written). RUNS pairs, the two programs alternated; CPU seconds
# (user + system) of each, their medians and the median ratio. MSS is MIT-licensed reference material
# and is not part of this repository: MSS_DIR names the folder holding drivers_mss_openloop.m and mss/.
#   MSS_DIR=/work/shared/reference/remus100 scripts/mss-vs-divesim.sh [RUNS] [TF] [BUILD_DIR]
#   (default 3 runs, TF = 600 s, build/release; needs `apt-get install octave`)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-3}
tf=${2:-600}
build=${3:-$root/build/release}
mss=${MSS_DIR:-/work/shared/reference/remus100}
exe=$build/app/divesim
[ -x "$exe" ] || { echo "no $exe: build it first (cmake --build $build --target divesim)" >&2; exit 2; }
[ -f "$mss/drivers_mss_openloop.m" ] || { echo "no $mss/drivers_mss_openloop.m: set MSS_DIR" >&2; exit 2; }
command -v octave-cli >/dev/null || { echo "needs octave-cli (apt-get install octave)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "needs GNU time as /usr/bin/time (apt-get install time)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export DIVESIM_DATA_DIR=${DIVESIM_DATA_DIR:-$root}
sed -E -e "s/^duration_s *= *[0-9.]+/duration_s = $tf/" -e 's/^step_s *= *[0-9.]+/step_s = 0.02/' \
  "$root/assets/scenarios/remus_ref1_openloop.toml" >"$work/ref1.toml"
grep -q "^duration_s = $tf\$" "$work/ref1.toml" && grep -q '^step_s = 0.02$' "$work/ref1.toml" ||
  { echo "could not set duration_s and step_s in the copy" >&2; exit 1; }

cpu() { awk '{print $1 + $2}' "$1"; }
: >"$work/mss" && : >"$work/divesim"
for i in $(seq 1 "$runs"); do
  (cd "$mss" && /usr/bin/time -o "$work/t" -f '%U %S' octave-cli --norc --eval \
    "model='remus'; integ='rk4'; h=0.02; Tf=$tf; run('drivers_mss_openloop.m')" >/dev/null 2>&1)
  cpu "$work/t" >>"$work/mss"
  /usr/bin/time -o "$work/t" -f '%U %S' "$exe" run "$work/ref1.toml" -o "$work/out" -q >/dev/null 2>&1
  cpu "$work/t" >>"$work/divesim"
  echo "pair $i: MSS $(tail -1 "$work/mss") s, divesim $(tail -1 "$work/divesim") s CPU"
done
median() { sort -g "$1" | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
paste "$work/mss" "$work/divesim" | awk '{print $1 / ($2 > 0 ? $2 : 0.005)}' >"$work/ratio"
echo "$tf s of REMUS 100 at h = 0.02 s, medians of $runs: MSS $(median "$work/mss") s CPU," \
  "divesim $(median "$work/divesim") s CPU, MSS / divesim $(median "$work/ratio")x"
