#!/usr/bin/python3
"""The Python API's speed (docs/python.md, "Speed"), measured with Debian's python3:

  1. a 600 s run of stern_plus40 by divesim.run, against the same run by sim::Simulation in C++
     (tests/bench/bench_sim, BM_Simulation600sBullet): the ratio of the medians, the two programs
     alternated round by round so that a change in the machine's load hits both;
  2. a Python controller at 50 Hz for 600 s: the dive of `default` cut to 600 s with the built-in "pid",
     against the same dive with a Python controller (a constant command, which measures the cost of
     the calls alone, and the Python port of the PID, examples/python/cascade_pid.py), alternated;
  3. telemetry to NumPy: the time to take every column of a 600 s run as arrays.

CPU times (of the thread that runs the simulation) are the steadier figures on a loaded machine.

  /usr/bin/python3 scripts/python-bench.py [BUILD_DIR] [--rounds 7]
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

root = Path(__file__).resolve().parents[1]
ap = argparse.ArgumentParser(description="Speed of the Python API against in-process C++")
ap.add_argument("build", nargs="?", default=str(root / "build" / "release"))
ap.add_argument("--rounds", type=int, default=7)
args = ap.parse_args()
build = Path(args.build)
sys.path.insert(0, str(build / "python"))
sys.path.insert(0, str(root / "examples" / "python"))
os.environ.setdefault("DIVESIM_DATA_DIR", str(root))

import divesim  # noqa: E402
from cascade_pid import CascadePid  # noqa: E402


def cpp_round():
    out = subprocess.run([str(build / "tests" / "bench" / "bench_sim"), "--benchmark_filter=BM_Simulation600sBullet",
                          "--benchmark_format=json"], capture_output=True, text=True,
                         check=True).stdout
    b = json.loads(out)["benchmarks"][0]
    return b["real_time"] / 1000.0, b["cpu_time"] / 1000.0  # ms -> s


def python_round(scenario, controller_factory=None, n=5, cpu=False):
    """Median wall time of n runs (with cpu: also the median CPU time of this thread, which runs the C++)."""
    wall, used = [], []
    for _ in range(n):
        c = controller_factory() if controller_factory else None
        start, start_cpu = time.perf_counter(), time.thread_time()
        divesim.run(scenario, controller=c)
        wall.append(time.perf_counter() - start)
        used.append(time.thread_time() - start_cpu)
    return (statistics.median(wall), statistics.median(used)) if cpu else statistics.median(wall)


class Constant(divesim.Controller):
    def update(self, m, ref, fb, dt):
        return 0.05


open_loop = divesim.load_scenario("stern_plus40")
dive = divesim.load_scenario("default")
dive.controller = "pid"
dive.duration = 600

cpp, py, cpp_cpu, py_cpu = [], [], [], []
base, const, port = [], [], []
for _ in range(args.rounds):
    wall, cpu = cpp_round()
    cpp.append(wall)
    cpp_cpu.append(cpu)
    wall, cpu = python_round(open_loop, cpu=True)
    py.append(wall)
    py_cpu.append(cpu)
    base.append(python_round(dive, cpu=True))
    const.append(python_round(dive, Constant, cpu=True))
    port.append(python_round(dive, CascadePid, cpu=True))
m = statistics.median
print(f"600 s stern_plus40 (Bullet), medians of {args.rounds} alternated rounds: C++ in-process (bench_sim) "
      f"{1000 * m(cpp):.1f} ms wall, {1000 * m(cpp_cpu):.1f} ms CPU; divesim.run {1000 * m(py):.1f} ms wall, "
      f"{1000 * m(py_cpu):.1f} ms CPU; ratio {m(py) / m(cpp):.3f} wall, {m(py_cpu) / m(cpp_cpu):.3f} CPU, median of "
      f"the rounds' ratios {m([p / c for p, c in zip(py, cpp)]):.3f} wall")
for i, what in ((0, "wall"), (1, "CPU")):
    b, k, p = (m([x[i] for x in runs]) for runs in (base, const, port))
    print(f"600 s dive at 50 Hz ({what}): built-in pid {1000 * b:.1f} ms; Python constant controller {1000 * k:.1f} ms "
          f"(+{1000 * (k - b):.1f} ms); Python port of the PID {1000 * p:.1f} ms (+{1000 * (p - b):.1f} ms); 30001 calls")
r = divesim.run(open_loop)
t = r.telemetry
start = time.perf_counter()
for _ in range(100):
    cols = [t[c] for c in t.keys()]
took = (time.perf_counter() - start) / 100
print(f"telemetry to NumPy: {len(cols)} columns of {len(t)} samples in {1e6 * took:.0f} us "
      f"(views, no copy: owndata={cols[3].flags.owndata})")
