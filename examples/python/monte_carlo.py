"""A Monte Carlo study from Python: the 10 m dive with a random ballast error and noisy sensors.

    /usr/bin/python3 examples/python/monte_carlo.py [--samples 40] [--duration S] [-o out/monte_carlo]

Each sample draws the ballast error delta_weight_N from N(0, 10 N) and a scenario seed (sensor
noise of noisy_sensors_kalman), runs the dive on a thread pool (the GIL is released while C++
runs) and the depth traces and the distribution of the final error are plotted with Matplotlib
to OUT/monte_carlo.png.
"""

import argparse
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import divesim  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="noisy_sensors_kalman")
    ap.add_argument("--samples", type=int, default=40)
    ap.add_argument("--duration", type=float)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("-o", "--output", default="out/monte_carlo")
    args = ap.parse_args(argv)

    base = divesim.load_scenario(args.scenario)
    if args.duration:
        base.duration = args.duration
    rng = np.random.default_rng(2026)
    draws = [(int(rng.integers(1, 2**62)), float(rng.normal(0.0, 10.0))) for _ in range(args.samples)]

    def one(draw):
        seed, dw = draw
        sc = base.copy()
        sc.seed = seed
        sc["vehicle.delta_weight_N"] = dw
        return divesim.run(sc)

    with ThreadPoolExecutor(args.threads) as pool:
        runs = list(pool.map(one, draws))
    final_error = np.array([r.telemetry["z_m"][-1] - r.telemetry["depth_ref_m"][-1] for r in runs])
    weights = np.array([dw for _, dw in draws])

    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    for r in runs:
        ax1.plot(r.telemetry["t_s"], r.telemetry["z_m"], lw=0.6, color="tab:blue", alpha=0.5)
    ax1.plot(runs[0].telemetry["t_s"], runs[0].telemetry["depth_ref_m"], "k--", lw=1, label="reference")
    ax1.invert_yaxis()
    ax1.set(xlabel="t [s]", ylabel="depth [m]", title=f"{base.name}: {args.samples} samples")
    ax1.legend()
    ax2.scatter(weights, final_error, s=12)
    ax2.set(xlabel="ballast error delta_weight [N]", ylabel="final depth error [m]", title="steady offset")
    fig.tight_layout()
    fig.savefig(out / "monte_carlo.png", dpi=100)
    slope = np.polyfit(weights, final_error, 1)[0]
    print(f"{args.samples} runs, {sum(r.completed for r in runs)} completed; final error "
          f"{final_error.mean():+.3f} +- {final_error.std(ddof=1):.3f} m, {1000 * slope:+.2f} mm per N of ballast; "
          f"plot {out / 'monte_carlo.png'}")
    return final_error


if __name__ == "__main__":
    main()
