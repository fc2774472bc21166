"""divesim.render: a video by `divesim render`, from a run or a telemetry file."""

import pytest

import divesim


def test_render_a_run_and_a_telemetry_file(tmp_path, divesim_cli):
    sc = divesim.load_scenario("default")
    sc.duration = 4
    r = divesim.run(sc)
    out = divesim.render(r, tmp_path / "run", size="160x90", t1=2, plots=False, divesim_cli=divesim_cli)
    assert (out / "dive.mp4").stat().st_size > 1000
    r.telemetry.write_csv(str(tmp_path / "t.csv"))
    divesim.render(tmp_path / "t.csv", tmp_path / "csv", size="160x90", t1=1, plots=False, divesim_cli=divesim_cli)
    assert (tmp_path / "csv" / "dive.mp4").stat().st_size > 1000
    with pytest.raises(RuntimeError, match=r"divesim render failed \(exit 2\):\ndivesim render: --size"):
        divesim.render(r, tmp_path / "bad", size="15x9", divesim_cli=divesim_cli)

