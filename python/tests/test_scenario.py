"""Scenarios from Python: listed, loaded, edited with the file's checks and messages, written."""

import pytest

import divesim


def test_scenarios_lists_the_shipped_ones():
    names = {s.name: s for s in divesim.scenarios()}
    assert "default" in names and "remus_pid_10m" in names
    assert names["default"].description.startswith("Fuzzy + MRAC")
    assert names["default"].path.endswith("assets/scenarios/default.toml")


def test_load_reads_the_file_keys_in_their_units():
    sc = divesim.load_scenario("default")
    assert sc.name == "default" and sc.duration == 800 and sc.controller == "fuzzy_mrac"
    assert sc.params["inner.gamma"] == 0.5
    assert sc["physics.control_rate_hz"] == 50
    assert sc.speed == 0.5
    assert sc.depth_reference == [{"t_s": 0, "depth_m": 15.0}] or sc.depth_reference[0]["depth_m"] == 15.0
    assert "vehicle.file" in sc and "no.such.key" not in sc


def test_a_bad_value_raises_value_error_naming_the_key_and_leaves_the_scenario_as_it_was():
    sc = divesim.load_scenario("default")
    with pytest.raises(ValueError, match=r"key 'physics\.step_s'.*expected"):
        sc["physics.step_s"] = -1.0
    assert sc["physics.step_s"] == 0.005
    with pytest.raises(ValueError, match=r"control\.params.*inner\.gamma"):
        sc.set_param("inner.gamma", -3.0)
    assert sc.params["inner.gamma"] == 0.5
    with pytest.raises(ValueError, match=r"duration_s"):
        sc.duration = 0
    with pytest.raises(ValueError, match=r"key 'vehicle\.delta_wieght_N': unknown key; did you mean 'delta_weight_N'"):
        sc["vehicle.delta_wieght_N"] = 1.0
    with pytest.raises(ValueError, match=r"unknown controller 'fuzy_mrac'"):
        sc.controller = "fuzy_mrac"
    assert sc.controller == "fuzzy_mrac"


def test_loading_a_bad_file_names_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(divesim.load_scenario("default").to_toml().replace("step_s = 0.005", "step_s = 2"))
    with pytest.raises(ValueError, match=r"bad\.toml:\d+:\d+: key 'physics\.step_s'"):
        divesim.load_scenario(bad)


def test_edits_of_controller_parameters_references_vehicle_environment_duration():
    sc = divesim.load_scenario("default")
    sc.controller = "pid"
    assert sc.params == {}
    sc.params = {"K_pz": 0.08, "prefilter_omega": 0.1}
    sc.speed = 1.0
    sc.depth_reference = [(0, 10.0), (100, 20.0, 0.1)]
    sc["vehicle.delta_weight_N"] = 22.4
    sc.environment = {"current": {"speed": {"mean_m_s": 0.2}, "direction": {"mean_deg": 90.0}}}
    sc.duration = 150
    sc.seed = 7
    assert (sc.controller, sc.params["K_pz"], sc.speed, sc.duration, sc.seed) == ("pid", 0.08, 1.0, 150, 7)
    assert sc.depth_reference[1] == {"t_s": 100, "depth_m": 20.0, "rate_m_s": 0.1}
    again = divesim.scenario_from_toml(sc.to_toml())
    # The same scenario, but for the provenance comment naming where it came from.
    assert again.to_toml().split("\n", 1)[1] == sc.to_toml().split("\n", 1)[1]
    r = divesim.run(sc)
    assert r.telemetry.controller == "pid" and r.telemetry.gains["K_pz"] == 0.08
    assert r.telemetry["depth_ref_m"][-1] == pytest.approx(15.0)  # 50 s into the 0.1 m/s ramp from 10 m


def test_copies_are_independent():
    a = divesim.load_scenario("default")
    b = a.copy()
    b.duration = 10
    assert a.duration == 800 and b.duration == 10
