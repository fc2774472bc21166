"""divesim.run gives what `divesim run` writes, byte for byte."""

import subprocess
import sys

import numpy as np
import pytest

import divesim


@pytest.mark.parametrize("name", ["default", "remus_pid_10m", "stern_plus40", "noisy_sensors_kalman"])
def test_run_matches_the_cli_byte_for_byte(name, cli_run, tmp_path):
    cli = cli_run(name)
    r = divesim.run(divesim.load_scenario(name))
    assert r.completed
    assert r.telemetry.to_csv().encode() == (cli / "telemetry.csv").read_bytes()
    assert r.metrics_json().encode() == (cli / "metrics.json").read_bytes()
    r.write(tmp_path / "py")
    for f in ("telemetry.csv", "metrics.json", "scenario.toml"):
        assert (tmp_path / "py" / f).read_bytes() == (cli / f).read_bytes(), f


def test_an_edited_scenario_runs_as_its_toml_does_from_the_cli(cli_run, tmp_path):
    sc = divesim.load_scenario("default")
    sc.duration = 120
    sc.set_param("inner.gamma", 0.6)
    sc["vehicle.delta_weight_N"] = 5.0
    sc.depth_reference = [(0, 8.0), (60, 12.0, 0.05)]
    path = tmp_path / "edited.toml"
    path.write_text(sc.to_toml())
    cli = cli_run(path)
    r = divesim.run(sc)
    assert r.telemetry.to_csv().encode() == (cli / "telemetry.csv").read_bytes()
    assert r.telemetry.gains["inner.gamma"] == 0.6


def test_telemetry_columns_are_views_of_the_samples_not_copies():
    r = divesim.run("stern_plus40")
    t = r.telemetry
    z = t["z_m"]
    assert z.dtype == np.float64 and len(z) == len(t)
    assert not z.flags.writeable and not z.flags.owndata
    assert z.base is not None
    assert z.strides[0] > 8  # strided over the samples
    assert np.array_equal(t["t_s"], (np.arange(len(t)) * 20) * 0.005)  # physics tick * step
    # The view keeps the telemetry alive after the result is gone.
    del r, t
    assert np.isfinite(z).all()


def test_metrics_are_the_dict_of_metrics_json_with_the_step_response_at_the_top():
    r = divesim.run(divesim.load_scenario("backstepping_3m"))
    m = r.metrics
    assert m["scenario"] == "backstepping_3m" and m["complete"] is True
    assert m["t90_s"] == m["depth"]["rise_time_t90_s"] == m["rise_time_t90_s"]
    assert 70 < m["t90_s"] < 85  # README: t90 = 77.6 s


def test_a_run_accepts_a_name_or_a_path():
    r = divesim.run("stern_plus40")
    assert r.telemetry.scenario == "stern_plus40"
    with pytest.raises(ValueError, match="unknown scenario 'stern_plus4'.*did you mean"):
        divesim.run("stern_plus4")


def test_importing_divesim_loads_no_graphics_library():
    """As the core executable (ctest cli_core_loads_no_graphics): a run in a fresh interpreter maps none."""
    code = ("import divesim; divesim.run('stern_plus40'); maps = open('/proc/self/maps').read(); "
            "print([x for x in ('libGL', 'OSMesa', 'libglfw', 'libX11', 'LLVM', 'divesim-graphics') if x in maps])")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"
