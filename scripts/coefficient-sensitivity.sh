#!/usr/bin/env bash
# Which 1 % coefficient changes the snapshot suite catches: every number of a vehicle file (default
# assets/vehicles/infante.toml; each element of an array on its own) is raised by 1 % in a scratch copy
# of the data, one at a time (the two names of an added-mass cross pair together), and the snapshot
# comparison of every shipped scenario (ScenarioSnapshot.MatchesGoldensAndRerunsByteIdentically: the
# telemetry and metrics goldens) is run on that copy through DIVESIM_DATA_DIR.
# The tree is never touched. Prints one markdown row per coefficient: caught (by how many scenarios,
# the first few named) or not caught; a zero stays zero and is not run.
#
#   scripts/coefficient-sensitivity.sh                  every coefficient of infante.toml
#   scripts/coefficient-sensitivity.sh roll.K_pp ...    only these (SECTION.KEY, or SECTION.KEY[i] for arrays)
#   DIVESIM_SENSITIVITY_FAST=1 scripts/...              stop each run at its first failing scenario
#                                                       (caught / not caught only; several times faster)
#   DIVESIM_SENSITIVITY_VEHICLE=vehicles/remus100.toml  another vehicle file under assets/
#
# DIVESIM_BUILD_DIR picks the build tree (default build/release); only the telemetry test is built.
# Frames are not compared: they are drawn from the same telemetry, and their 4-level bound is far
# coarser than the telemetry's (docs/snapshots.md).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${DIVESIM_BUILD_DIR:-build/release}"
vehicle="${DIVESIM_SENSITIVITY_VEHICLE:-vehicles/infante.toml}"
[[ -f "assets/$vehicle" ]] || { echo "coefficient-sensitivity: no assets/$vehicle" >&2; exit 2; }
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "coefficient-sensitivity: no build in $build (cmake --preset release first)" >&2
  exit 2
fi
cmake --build "$build" --target test_snapshot_telemetry -j "${DIVESIM_JOBS:-2}" >/dev/null
test_exe="$build/tests/snapshot/test_snapshot_telemetry"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cp -r assets "$scratch/assets"
ln -s "$PWD/shaders" "$scratch/shaders"
original="$scratch/original.toml"
cp "assets/$vehicle" "$original"

filter='Shipped/ScenarioSnapshot.MatchesGoldensAndRerunsByteIdentically/*'
fast=()
[[ "${DIVESIM_SENSITIVITY_FAST:-0}" == 1 ]] && fast=(--gtest_fail_fast)

# The vehicle file's numbers as "NAME<TAB>VALUE" lines, and a copy with one of them times 1.01.
edit() {
  python3 - "$original" "$@" <<'PY'
import re, sys
path, mode = sys.argv[1], sys.argv[2]
target = sys.argv[3] if len(sys.argv) > 3 else None
# The added-mass cross pairs are one value under two names (the reader refuses two): raised together.
pairs = {"added_mass.Y_rdot": "added_mass.N_vdot", "added_mass.Z_qdot": "added_mass.M_wdot"}
pairs.update({b: a for a, b in list(pairs.items())})
targets = {target, pairs.get(target)} - {None}
number = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
section, out = "", []
for line in open(path).read().splitlines(keepends=True):
    head = re.match(r"\s*\[([^\]]+)\]", line)
    if head:
        section = head.group(1).strip()
    m = re.match(r"(\s*)([A-Za-z_][A-Za-z0-9_]*)(\s*=\s*)([^#\n]*?)(\s*(?:#.*)?\n?)$", line)
    if not head and m:
        key, value = f"{section}.{m.group(2)}", m.group(4)
        if re.fullmatch(number, value):
            names = [(key, value, None)]
        elif re.fullmatch(r"\[\s*" + number + r"(\s*,\s*" + number + r")*\s*\]", value):
            names = [(f"{key}[{i}]", v, i) for i, v in enumerate(re.findall(number, value))]
        else:
            names = []
        for name, v, index in names:
            if mode == "list":
                print(f"{name}\t{v}")
            elif name in targets:
                new = f"{float(v) * 1.01:.10g}" if float(v) != 0.0 else v
                if index is None:
                    value = new
                else:
                    parts = re.findall(number, value)
                    parts[index] = new
                    value = "[" + ", ".join(parts) + "]"
                line = m.group(1) + m.group(2) + m.group(3) + value + m.group(5)
                if name == target:
                    print(f"{v} -> {new}", file=sys.stderr)
    out.append(line)
if mode == "write":
    sys.stdout.write("".join(out))
PY
}

mapfile -t all < <(edit list | cut -f1)
wanted=("$@")
[[ ${#wanted[@]} -eq 0 ]] && wanted=("${all[@]}")
echo "| coefficient | value | +1 % | caught by |"
echo "|---|---|---|---|"
caught=0 missed=0 zero=0
for name in "${wanted[@]}"; do
  value=$(edit list | awk -F'\t' -v n="$name" '$1 == n {print $2}')
  if [[ -z "$value" ]]; then
    echo "coefficient-sensitivity: no number '$name' in assets/$vehicle (names: ${all[*]})" >&2
    exit 2
  fi
  if python3 -c "import sys; sys.exit(0 if float('$value') == 0.0 else 1)"; then
    echo "| \`$name\` | $value | (zero) | not run: 1 % of zero is no change |"
    zero=$((zero + 1))
    continue
  fi
  change=$(edit write "$name" 2>&1 >"$scratch/assets/$vehicle")
  output=$(DIVESIM_DATA_DIR="$scratch" "$test_exe" --gtest_filter="$filter" --gtest_brief=1 "${fast[@]}" 2>&1 || true)
  scenarios=$(grep -o 'FAILED  \] Shipped/ScenarioSnapshot\.[A-Za-z]*/[A-Za-z0-9_]*' <<<"$output" |
    sed 's|.*/||' | sort -u || true)
  count=$(grep -c . <<<"$scenarios" || true)
  if [[ "$count" -gt 0 ]]; then
    names=$(head -4 <<<"$scenarios" | paste -sd, - | sed 's/,/, /g')
    [[ "$count" -gt 4 ]] && names="$names, ..."
    if [[ ${#fast[@]} -gt 0 ]]; then
      echo "| \`$name\` | $value | ${change#* -> } | caught (first: $names) |"
    else
      plural=s
      [[ "$count" -eq 1 ]] && plural=
      echo "| \`$name\` | $value | ${change#* -> } | $count scenario$plural ($names) |"
    fi
    caught=$((caught + 1))
  elif grep -q '^\[  PASSED  \]' <<<"$output"; then
    echo "| \`$name\` | $value | ${change#* -> } | **not caught** |"
    missed=$((missed + 1))
  else
    echo "coefficient-sensitivity: the snapshot test did not run with $name +1 %:" >&2
    tail -5 <<<"$output" >&2
    exit 1
  fi
  cp "$original" "$scratch/assets/$vehicle"
done
echo
echo "caught $caught, not caught $missed, zero $zero (each +1 % in assets/$vehicle, on every shipped scenario)"
