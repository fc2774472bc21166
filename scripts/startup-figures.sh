#!/usr/bin/env bash
# Startup and whole-run figures of divesim as processes on this machine, next to the in-process
# simulation benchmark:
#   - divesim --version: wall time and peak RSS (targets: <= 10 ms, <= 15 MB);
#   - divesim run fuzzy_mrac_10m cut to 600 s (a temporary copy of the scenario with duration_s = 600):
#     wall time and peak RSS (target: <= 0.2 s wall, telemetry CSV included);
#   - bench_sim's 600 s Bullet run inside one process (tests/bench/bench_sim.cpp), when it is built.
# Each figure is the median of RUNS runs (default 15, at least 10), the two commands alternated so
# that a change in the machine's load shows in both. Wall and CPU time are both printed: on a shared,
# loaded machine the wall time includes waiting for a core.
#   scripts/startup-figures.sh [BUILD_DIR] [RUNS]     (default build/release, 15)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
runs=${2:-15}
exe=$build/app/divesim
[ -x "$exe" ] || { echo "no $exe: build it first (cmake --build $build --target divesim)" >&2; exit 2; }
[ "$runs" -ge 10 ] || { echo "RUNS must be at least 10" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "needs GNU time as /usr/bin/time (apt-get install time)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export DIVESIM_DATA_DIR=${DIVESIM_DATA_DIR:-$root}
# The scenario's vehicle file is found beside the copy or under assets/ (DIVESIM_DATA_DIR).
sed -E 's/^duration_s *= *[0-9.]+/duration_s = 600/' "$root/assets/scenarios/fuzzy_mrac_10m.toml" >"$work/fuzzy_mrac_600s.toml"
grep -q '^duration_s = 600$' "$work/fuzzy_mrac_600s.toml" || { echo "could not set duration_s in the copy" >&2; exit 1; }

# Children's CPU time (user + system) in ms from the output of bash's `times` in file $1 (ms
# resolution). `times` itself must run in this shell, not in a $(...) subshell, which has no children.
children_cpu_ms() {
  tail -n 1 "$1" | awk '{ split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%.3f\n", (u[1] * 60 + u[2] + s[1] * 60 + s[2]) * 1000 }'
}

# One run of the command: appends its wall ms (bash's clock around fork + exec + exit) to $1 and
# its CPU ms to $2. On a loaded machine wall time includes waiting for a core; CPU time does not.
measure() {
  local wall_file=$1 cpu_file=$2
  shift 2
  local start end
  times >"$work/times0"
  start=$EPOCHREALTIME
  "$@" >/dev/null 2>&1
  end=$EPOCHREALTIME
  times >"$work/times1"
  echo "(${end/./} - ${start/./}) / 1000" | bc -l >>"$wall_file"
  echo "$(children_cpu_ms "$work/times1") - $(children_cpu_ms "$work/times0")" | bc -l >>"$cpu_file"
}

# Peak resident set of one run of the command, in MB (GNU time's %M, in kB).
peak_mb() {
  /usr/bin/time -f %M -o "$work/rss" "$@" >/dev/null 2>&1
  echo "$(tail -n 1 "$work/rss") / 1024" | bc -l
}

median() {
  sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

run_cmd=("$exe" run "$work/fuzzy_mrac_600s.toml" -o "$work/run" -q)
"${run_cmd[@]}" >/dev/null || { echo "divesim run failed:" >&2; "${run_cmd[@]}" >&2; exit 1; }  # also warms the page cache
: >"$work/version_ms" >"$work/version_cpu" >"$work/version_mb" >"$work/run_ms" >"$work/run_cpu" >"$work/run_mb"
for ((i = 0; i < runs; i++)); do
  measure "$work/version_ms" "$work/version_cpu" "$exe" --version
  measure "$work/run_ms" "$work/run_cpu" "${run_cmd[@]}"
  peak_mb "$exe" --version >>"$work/version_mb"
  peak_mb "${run_cmd[@]}" >>"$work/run_mb"
done

samples=$(wc -l <"$work/run/telemetry.csv")
printf 'divesim %s, %s, medians of %d alternated runs\n' "$("$exe" --version | cut -d' ' -f2)" "$exe" "$runs"
printf '  %-42s %8s %8s %8s\n' "" "wall ms" "CPU ms" "peak MB"
printf '  %-42s %8.1f %8.1f %8.1f   targets: <= 10 ms wall, <= 15 MB\n' "divesim --version" \
  "$(median <"$work/version_ms")" "$(median <"$work/version_cpu")" "$(median <"$work/version_mb")"
printf '  %-42s %8.1f %8.1f %8.1f   target: <= 200 ms wall\n' \
  "divesim run fuzzy_mrac_10m, 600 s, $((samples - 1)) rows" "$(median <"$work/run_ms")" \
  "$(median <"$work/run_cpu")" "$(median <"$work/run_mb")"

bench=$build/tests/bench/bench_sim
if [ -x "$bench" ]; then
  # The simulation alone, no process start, no scenario parsing, no CSV (stern_plus40, 600 s).
  line=$("$bench" --benchmark_filter='BM_Simulation600sBullet$' --benchmark_min_time=1 2>/dev/null |
         grep -E '^BM_Simulation600sBullet ')
  printf '  %-42s %8.1f %8.1f %8s   (bench_sim, in process: no start, no parsing, no CSV)\n' \
    "Simulation::run, stern_plus40, 600 s, Bullet" "$(awk '{ print $2 }' <<<"$line")" "$(awk '{ print $4 }' <<<"$line")" "-"
else
  echo "  in-process figure: build tests/bench/bench_sim (DIVESIM_BENCH=ON) and run"
  echo "    $build/tests/bench/bench_sim --benchmark_filter=BM_Simulation600sBullet"
fi
