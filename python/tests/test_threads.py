"""Runs on Python threads (the GIL released while C++ runs) give the results of runs one at a time."""

from concurrent.futures import ThreadPoolExecutor

import divesim
from cascade_pid import CascadePid


def scenario(name, duration):
    sc = divesim.load_scenario(name)
    sc.duration = duration
    return sc


CASES = [("default", 200, None), ("backstepping_3m", 100, None), ("remus_pid_10m", 100, None),
         ("noisy_sensors_kalman", 100, None), ("current_dive", 100, None), ("default", 150, "python_pid")]


def one(case):
    name, duration, controller = case
    sc = scenario(name, duration)
    if controller:
        sc.controller = "pid"
    return divesim.run(sc, controller=CascadePid() if controller else None).telemetry.to_csv()


def test_parallel_runs_give_the_sequential_results():
    sequential = [one(c) for c in CASES]
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = list(pool.map(one, CASES * 2))
    assert parallel == sequential * 2


def test_parallel_simulations_stepped_from_threads_give_the_sequential_results():
    def stepped(case):
        name, duration, _ = case
        sim = divesim.Simulation(scenario(name, duration))
        while sim.step(97) == "running":
            pass
        return sim.telemetry().to_csv()

    sequential = [stepped(c) for c in CASES[:4]]
    with ThreadPoolExecutor(max_workers=4) as pool:
        assert list(pool.map(stepped, CASES[:4])) == sequential
