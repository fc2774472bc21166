"""Tuning the cascade PID's depth gains with scipy.optimize for the least IAE on the 10 m dive.

    /usr/bin/python3 examples/python/tune_pid.py [--maxiter 40] [--duration S]

Nelder-Mead over (K_pz, K_iz, prefilter_omega) in log space, each evaluation one divesim.run of
the scenario with the built-in "pid" controller; the gains stay inside their registered ranges
(an out-of-range trial raises ValueError naming the parameter and scores as infinitely bad).
"""

import argparse
import math

import numpy as np
from scipy.optimize import minimize

import divesim

NAMES = ("K_pz", "K_iz", "prefilter_omega")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="fuzzy_mrac_10m")
    ap.add_argument("--duration", type=float, help="seconds to simulate (default: the scenario's)")
    ap.add_argument("--maxiter", type=int, default=40, help="Nelder-Mead iterations")
    args = ap.parse_args(argv)

    sc = divesim.load_scenario(args.scenario)
    sc.controller = "pid"
    if args.duration:
        sc.duration = args.duration
    defaults = divesim.controller_info("pid").parameters
    x0 = np.log([defaults[n]["default"] for n in NAMES])

    def iae(x):
        trial = sc.copy()
        try:
            trial.params = dict(zip(NAMES, np.exp(x).tolist()))
        except ValueError:
            return math.inf
        r = divesim.run(trial)
        return r.metrics["iae_m_s"] if r.completed else math.inf

    start = iae(x0)
    best = minimize(iae, x0, method="Nelder-Mead", options={"maxiter": args.maxiter, "xatol": 1e-3, "fatol": 1e-2})
    best["start_iae"] = start
    gains = dict(zip(NAMES, np.exp(best.x)))
    print(f"{args.scenario}, {sc.duration:g} s: IAE {start:.1f} m s with the default gains, "
          f"{best.fun:.1f} m s after {best.nit} iterations ({best.nfev} runs)")
    for name in NAMES:
        print(f"  {name:<16}{defaults[name]['default']:>10.4g} -> {gains[name]:.4g} {defaults[name]['unit']}")
    return best


if __name__ == "__main__":
    main()
