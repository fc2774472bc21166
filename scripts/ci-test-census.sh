#!/usr/bin/env bash
# The test census after a ctest run: which tests were registered (`ctest -N --show-only=json-v1`), which
# of them ran and how they ended (the run's JUnit file, `ctest --output-junit`). Prints "LABEL: N run"
# per label and a final "N passed, N failed" line, and fails when the suite was not whole:
#   - a registered test was skipped (SKIP_RETURN_CODE, GTEST_SKIP), disabled or not run at all,
#   - a test this kind of build registers on a set-up machine is missing (the window tests are only
#     registered when xvfb-run is found; the Slurm test skips itself without slurm-wlm, munge or root),
#   - a label the build should have has no test that ran.
# A failed test fails the census too, so the script's status alone says whether the suite passed.
#
#   scripts/ci-test-census.sh [--partial] PRESET JUNIT.xml [BUILD_DIR]
#
# PRESET (release, debug, asan, headless, norender) says what the build (default: build/PRESET) must
# hold: headless builds have no GLFW window tests, norender builds no renderer tests at all.
# --partial: ctest was given a selection (-R, -L, ...): only what ran is counted and checked.
# Outside CI (CI is not "true"), DIVESIM_CENSUS_ALLOW_SKIP="name,..." lets the named tests be skipped,
# e.g. slurm_job_array for a developer who is not root; on CI nothing may be skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
partial=0
if [ "${1:-}" = "--partial" ]; then
  partial=1
  shift
fi
preset="${1:?usage: ci-test-census.sh [--partial] PRESET JUNIT.xml [BUILD_DIR]}"
junit="${2:?usage: ci-test-census.sh [--partial] PRESET JUNIT.xml [BUILD_DIR]}"
build="${3:-build/$preset}"
[ -f "$junit" ] || { echo "census: no ctest results at $junit (ctest --output-junit)" >&2; exit 1; }
registered=$(mktemp)
trap 'rm -f "$registered"' EXIT
ctest --test-dir "$build" -N --show-only=json-v1 > "$registered"

allow_skip="${DIVESIM_CENSUS_ALLOW_SKIP:-}"
if [ "${CI:-}" = "true" ] && [ -n "$allow_skip" ]; then
  echo "census: DIVESIM_CENSUS_ALLOW_SKIP is ignored on CI (CI=true)"
  allow_skip=""
fi

python3 - "$preset" "$registered" "$junit" "$partial" "$allow_skip" <<'PY'
import json
import sys
import xml.etree.ElementTree as ET

preset, registered_path, junit_path, partial, allow_skip = sys.argv[1:]
partial = partial == "1"
allowed = {name for name in allow_skip.split(",") if name}

# What each kind of build registers on a machine set up by scripts/setup-debian.sh.
ALL_LABELS = {"unit", "control", "env", "sim", "scenario", "cli", "robustness", "snapshot", "sweep", "slow",
              "slurm", "render", "gui"}
ALL_NAMED = {"gui_window_under_xvfb", "render_window_under_xvfb", "slurm_job_array"}
if preset in ("release", "debug", "asan"):
    labels, named = ALL_LABELS, ALL_NAMED
elif preset == "headless":  # renderer, no GLFW
    labels, named = ALL_LABELS - {"gui"}, {"slurm_job_array"}
elif preset == "norender":  # simulation only
    labels, named = ALL_LABELS - {"gui", "render"}, {"slurm_job_array"}
else:
    sys.exit(f"census: unknown preset '{preset}' (release, debug, asan, headless, norender)")
# The Python module's tests: every preset but the sanitizer one, which builds no module (a sanitized
# extension cannot be loaded into Debian's unsanitized python3). The sanitizer preset also registers
# no slow test (DIVESIM_SLOW_TESTS=OFF: the shipped sweep, whose code the sweep tests run there).
if preset != "asan":
    labels = labels | {"python"}
else:
    labels = labels - {"slow"}

with open(registered_path) as f:
    tests = json.load(f)["tests"]
label_of = {}
for t in tests:
    props = {p["name"]: p["value"] for p in t.get("properties", [])}
    label_of[t["name"]] = props.get("LABELS", [])

results = {}
for case in ET.parse(junit_path).getroot().iter("testcase"):
    skipped = case.find("skipped")
    results[case.get("name")] = (case.get("status"),
                                 skipped.get("message", "") if skipped is not None else "")

problems = []
run = {name: status for name, (status, _) in results.items() if status in ("run", "fail")}
for name, (status, why) in sorted(results.items()):
    if status == "notrun":
        if name in allowed:
            print(f"census: {name} skipped ({why or 'not run'}), allowed by DIVESIM_CENSUS_ALLOW_SKIP")
        else:
            problems.append(f"{name} was skipped ({why or 'not run'})")
    elif status == "disabled":
        problems.append(f"{name} is disabled")
    elif status not in ("run", "fail"):
        problems.append(f"{name} has the unknown ctest status '{status}'")
for name in sorted(set(results) - set(label_of)):
    problems.append(f"{name} ran but is not registered in {preset}'s build (stale results?)")
if not partial:
    for name in sorted(set(label_of) - set(results)):
        problems.append(f"{name} is registered but was not run")
    for name in sorted(named - set(label_of)):
        problems.append(f"{name} is not registered (a {preset} build on a set-up machine has it)")

counts, missed = {}, {}
for name in results:
    tally = counts if name in run else missed
    for label in label_of.get(name, []) or ["(no label)"]:
        tally[label] = tally.get(label, 0) + 1
for label in sorted(set(counts) | set(missed) | (set() if partial else labels)):
    print(f"{label}: {counts.get(label, 0)} run" + (f", {missed[label]} not run" if label in missed else ""))
    waived = all(name in allowed for name, ls in label_of.items() if label in ls)  # only allowed skips
    if not partial and label in labels and counts.get(label, 0) == 0 and not waived:
        problems.append(f"no test with the label '{label}' ran")

for p in problems:
    print(f"census: FAILED: {p}")
passed = sum(1 for s in run.values() if s == "run")
failed = sum(1 for s in run.values() if s == "fail")
not_run = len(results) - len(run)
print(f"census: {len(label_of)} registered, {len(run)} run, {not_run} skipped or not run"
      + (" (a selection: --partial)" if partial else ""))
print(f"{passed} passed, {failed} failed")
sys.exit(1 if problems or failed else 0)
PY
