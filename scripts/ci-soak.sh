#!/usr/bin/env bash
# Soak (docs/reliability.md "Soak"): one simulated day of closed-loop depth keeping, no rendering, then the figures:
# wall time, peak memory, telemetry size and samples, and a scan of every value for NaN/Inf.
# A 1-hour run of the same scenario is measured too, so "bounded memory" is a comparison, not a
# single number: memory grows only by the decimated telemetry it keeps (duration * output rate).
# Not part of ctest (minutes of wall time). Usage: scripts/ci-soak.sh [build-dir] (default build/hard).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/hard}"
exe="$build/app/divesim"
[ -x "$exe" ] || { echo "ci-soak: $exe not built (cmake --build $build --target divesim)" >&2; exit 1; }
work="$build/soak"
rm -rf "$work" && mkdir -p "$work"

day=tests/robustness/soak_24h.toml
hour="$work/soak_1h.toml"
# The same scenario cut to its first hour (depth points after it dropped; vehicle path made absolute).
python3 - "$day" "$hour" "$PWD/assets/vehicles/infante.toml" <<'PY'
import re, sys
text = open(sys.argv[1]).read().replace('file = "vehicles/infante.toml"', 'file = "%s"' % sys.argv[3])
head, *points = text.split("[[reference.depth]]\n")
keep = [p for p in points if float(re.search(r"t_s = ([0-9.]+)", p).group(1)) < 3600]
head = head.replace("duration_s = 86400", "duration_s = 3600").replace('name = "soak_24h"', 'name = "soak_1h"')
open(sys.argv[2], "w").write(head + "".join("[[reference.depth]]\n" + p for p in keep))
PY

measure() {  # name scenario -> prints "name wall_s peak_rss_kib status"
  local name="$1" scenario="$2" status=0
  /usr/bin/time -f "%e %M" -o "$work/$name.time" "$exe" run "$scenario" -o "$work/$name" -q \
      > "$work/$name.stdout" 2> "$work/$name.stderr" || status=$?
  read -r wall rss < <(tail -n 1 "$work/$name.time")
  echo "$name $wall $rss $status"
}

echo "ci-soak: 1 h run ..."
read -r _ wall1 rss1 st1 < <(measure hour "$hour")
echo "ci-soak: 24 h run ..."
read -r _ wall24 rss24 st24 < <(measure day "$day")

python3 - "$work" "$wall1" "$rss1" "$st1" "$wall24" "$rss24" "$st24" <<'PY'
import csv, math, os, sys
work, wall1, rss1, st1, wall24, rss24, st24 = sys.argv[1:]
def scan(name):
    path = os.path.join(work, name, "telemetry.csv")
    meta, rows, bad = {}, 0, 0
    with open(path) as f:
        lines = [l for l in f]
    body = [l for l in lines if not l.startswith("#")]
    for l in lines:
        if l.startswith("# complete:"): meta["complete"] = l.split(":", 1)[1].strip()
    reader = csv.reader(body)
    header = next(reader)
    z = header.index("z_m"); dref = header.index("depth_ref_m")
    worst = 0.0; late = []
    for r in reader:
        rows += 1
        vals = [float(x) for x in r]
        bad += sum(1 for v in vals if not math.isfinite(v))
        if math.isfinite(vals[dref]): worst = max(worst, abs(vals[z] - vals[dref]))
    return os.path.getsize(path), rows, bad, meta.get("complete"), worst
for label, name, wall, rss, st in (("1 h", "hour", wall1, rss1, st1), ("24 h", "day", wall24, rss24, st24)):
    size, rows, bad, complete, worst = scan(name)
    print(f"soak {label:>4}: exit {st}, wall {float(wall):.1f} s ({(3600 if name=='hour' else 86400)/float(wall):.0f}x real time), "
          f"peak RSS {int(rss)/1024:.1f} MiB, telemetry {size/1e6:.2f} MB / {rows} samples, "
          f"non-finite values {bad}, complete {complete}, max |z - depth_ref| {worst:.2f} m")
ok = st1 == "0" and st24 == "0"
sys.exit(0 if ok else 1)
PY
