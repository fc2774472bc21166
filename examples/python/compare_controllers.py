"""A depth controller written in Python against the built-in ones, on the 10 m dive.

    /usr/bin/python3 examples/python/compare_controllers.py [--scenario fuzzy_mrac_10m] [--duration S]

Runs the scenario with each built-in controller (its own defaults and the vehicle's nominal model)
and with the Python port of the cascade PID (cascade_pid.py), and prints the step-response figures
of each. The Python PID and the built-in "pid" give the same numbers: the same law, the same inputs.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import divesim  # noqa: E402
from cascade_pid import CascadePid  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="fuzzy_mrac_10m")
    ap.add_argument("--duration", type=float, help="seconds to simulate (default: the scenario's)")
    ap.add_argument("--controllers", default="fuzzy_mrac,backstepping,pid")
    args = ap.parse_args(argv)

    base = divesim.load_scenario(args.scenario)
    if args.duration:
        base.duration = args.duration
    rows = []
    for name in args.controllers.split(","):
        sc = base.copy()
        sc.controller = name
        rows.append((name, divesim.run(sc)))
    sc = base.copy()
    sc.controller = "pid"  # the rate and speed hold of [control]; the Python controller replaces "pid"
    rows.append(("python_pid", divesim.run(sc, controller=CascadePid())))

    print(f"{args.scenario}, {base.duration:g} s")
    print(f"{'controller':<14}{'t90 [s]':>10}{'settle 5% [s]':>15}{'overshoot [%]':>15}{'IAE [m s]':>11}"
          f"{'wall [ms]':>11}")
    for name, r in rows:
        m = r.metrics
        print(f"{name:<14}{m['t90_s'] or float('nan'):>10.1f}{m['settling_time_5pct_s'] or float('nan'):>15.1f}"
              f"{m['overshoot_pct'] or 0:>15.2f}{m['iae_m_s']:>11.1f}{1000 * r.wall_s:>11.1f}")
    pid = dict(rows)["pid"].telemetry["z_m"]
    python_pid = dict(rows)["python_pid"].telemetry["z_m"]
    print(f"python_pid - pid: max |dz| = {abs(python_pid - pid).max():.3g} m")


if __name__ == "__main__":
    main()
