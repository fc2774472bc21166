"""divesim.linearize is `divesim linearize`: the same linearization.json, as a dict, and its report."""

import json
import subprocess

import pytest

import divesim


@pytest.mark.parametrize("scenario", ["fuzzy_mrac_10m", "remus_pid_10m", "mrac_pitch_0p5rad_thesis_tf"])
def test_linearize_gives_the_commands_json(divesim_cli, tmp_path, scenario):
    out = tmp_path / "lin"
    done = subprocess.run([divesim_cli, "linearize", scenario, "-o", str(out), "--no-figure"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    lin = divesim.linearize(scenario)
    report = lin.pop("report")
    assert lin == json.loads((out / "linearization.json").read_text())
    assert report.strip() and report.strip() in done.stdout


def test_infante_at_half_a_metre_per_second_is_model_md_1_5():
    lin = divesim.linearize(divesim.load_scenario("fuzzy_mrac_10m"))
    assert lin["trim"]["thrust_N"] == pytest.approx(8.85, abs=1e-6)
    text = json.dumps(lin)
    # model.md §1.5: theta/delta_s = (-0.05235 s - 0.04714) / (s^3 + 2.8053 s^2 + 1.3750 s + 0.13715)
    assert "stern_to_pitch" in text
    assert "-0.0523" in lin["report"] and "2.805" in lin["report"]


def test_a_scenario_without_forward_speed_raises_value_error():
    s = divesim.load_scenario("fuzzy_mrac_10m")
    s["reference.speed_m_s"] = 0.0
    with pytest.raises(ValueError, match="speed"):
        divesim.linearize(s)
