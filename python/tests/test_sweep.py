"""divesim.sweep: the runs of `divesim sweep`, as arrays."""

import csv
import math
import subprocess
from pathlib import Path

import numpy as np

import divesim

SWEEP = Path(__file__).resolve().parents[2] / "tests" / "sweep" / "data" / "small_sweep.toml"


def test_the_run_table_and_envelopes_are_the_clis(divesim_cli, tmp_path):
    r = divesim.sweep(SWEEP, threads=2)
    assert r.run_count == 12 and len(r.runs["index"]) == 12
    subprocess.run([divesim_cli, "sweep", str(SWEEP), "-o", str(tmp_path), "--threads", "2"], check=True,
                   capture_output=True)
    with open(tmp_path / "runs.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    assert len(rows) == 12
    for name in ("t90_s", "iae_m_s", "overshoot_pct", "stern_travel_rad"):
        cli = np.array([float(row[name]) if row[name] not in ("", "nan", "NaN") else math.nan for row in rows])
        np.testing.assert_array_equal(r.runs[name], cli, err_msg=name)
    assert set(r.envelopes) == {"pid__dive3m__calm", "pid__dive3m__all", "bs__dive3m__calm", "bs__dive3m__all"}
    e = r.envelopes["bs__dive3m__all"]
    assert len(e["t_s"]) == 121 and e["runs"] == 3
    assert (e["depth_m_min"] <= e["depth_m_p50"]).all() and (e["depth_m_p50"] <= e["depth_m_max"]).all()
    assert r.summary["name"] == "small" if "name" in r.summary else r.summary


def test_a_partial_sweep_has_the_envelopes_of_its_whole_cases():
    r = divesim.sweep(SWEEP, threads=1, runs=4)
    assert len(r.runs["index"]) == 4 and list(r.envelopes) == ["pid__dive3m__calm"] and r.summary is None
