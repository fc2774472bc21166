"""Controllers written in Python: what they get, where their signals go, how their failures stop a run."""

import math

import numpy as np
import pytest

import divesim
from cascade_pid import CascadePid


def pid_scenario(name="default", duration=300):
    sc = divesim.load_scenario(name)
    sc.controller = "pid"
    sc.duration = duration
    return sc


@pytest.mark.parametrize("name, params", [
    ("default", {}),
    ("default", {"K_pz": 0.5, "schedule_theta_max": 0, "theta_max_deg": 12.0}),  # saturates the outer loop
    ("remus_pid_10m", None),  # component build-up vehicle: model parameters from its linearisation
])
def test_a_python_port_of_the_pid_gives_the_cpp_telemetry_to_1e_12(name, params):
    sc = divesim.load_scenario(name) if params is None else pid_scenario(name)
    if params:
        sc.params = params
    cpp = divesim.run(sc).telemetry
    py = divesim.run(sc, controller=CascadePid()).telemetry
    assert py.controller == "python_pid" and cpp.controller == "pid"
    assert py.gains == cpp.gains  # the same parameters from the scenario and the vehicle
    assert py.keys() == cpp.keys()  # the same signal columns
    assert len(py) == len(cpp) and py.complete and cpp.complete
    for column in cpp.keys():
        np.testing.assert_allclose(py[column], cpp[column], rtol=0, atol=1e-12, err_msg=column)


class Recorder(divesim.Controller):
    """Records what it is given; commands a constant stern angle."""

    name = "recorder"
    signals = [divesim.Signal("twice_z", "m", "2 z")]

    def __init__(self):
        self.calls = []
        self.z = 0.0  # signal_values() is read after reset() too, before the first update

    def update(self, m, ref, fb, dt):
        self.calls.append((m.copy(), ref.copy(), fb.copy(), dt))
        self.z = m.z
        return 0.01

    def signal_values(self):
        return [2 * self.z]


def test_the_controller_is_called_at_the_control_rate_with_the_measurement_reference_and_feedback():
    sc = pid_scenario(duration=10)
    sc["control.rate_hz"] = 10
    c = Recorder()
    r = divesim.run(sc, controller=c)
    assert len(c.calls) == 10 * 10 + 1  # t = 0 .. 10 s at 10 Hz
    t = [call[0].t for call in c.calls]
    assert t[:3] == [0.0, 0.1, 0.2]
    m, ref, fb, dt = c.calls[-1]
    assert dt == pytest.approx(0.1, abs=1e-15)
    assert ref.z == 15.0 and ref.u == 0.5
    assert fb.stern_applied == pytest.approx(0.01)
    tel = r.telemetry
    assert tel["twice_z[m]"][0] == 10.0  # its signal in the telemetry, from the 5 m start
    np.testing.assert_array_equal(tel["stern_cmd_rad"], 0.01)
    assert m.z == pytest.approx(tel["z_m"][-1], abs=1e-12)


class Failing(divesim.Controller):
    def __init__(self, at, what):
        self.at, self.what = at, what

    def update(self, m, ref, fb, dt):
        if m.t >= self.at:
            if self.what == "raise":
                raise ZeroDivisionError("boom")
            return math.nan
        return 0.0


def test_an_exception_stops_the_run_with_the_time_in_the_message_and_keeps_the_telemetry(tmp_path):
    with pytest.raises(divesim.ControllerError, match=r"'Failing' raised at t = 12\.34 s: ZeroDivisionError: boom") as e:
        divesim.run(pid_scenario(duration=60), controller=Failing(12.34, "raise"))
    r = e.value.result
    assert isinstance(e.value.__cause__, ZeroDivisionError)
    assert not r.completed and not r.telemetry.complete
    assert "t = 12.34 s" in r.stop_reason
    assert r.telemetry["t_s"][-1] == pytest.approx(12.3)  # the samples up to then
    r.write(tmp_path)  # written as a failed run is, marked incomplete
    assert "# complete: false" in (tmp_path / "telemetry.csv").read_text()


def test_a_nan_command_is_caught_like_a_cpp_controllers():
    r = divesim.run(pid_scenario(duration=60), controller=Failing(5.0, "nan"))
    assert not r.completed
    assert r.stop_reason.startswith("non-finite state at t = 5.0"), r.stop_reason
    assert math.isnan(r.telemetry["stern_cmd_rad"][-1])
    assert np.isfinite(r.telemetry["z_m"]).all()


def test_an_exception_at_the_first_command_raises_without_telemetry():
    with pytest.raises(divesim.ControllerError, match=r"at t = 0 s"):
        divesim.run(pid_scenario(duration=10), controller=Failing(0.0, "raise"))


def test_parameters_come_from_the_scenario_and_are_checked_like_cpp_ones():
    sc = pid_scenario(duration=10)
    sc.params = {"K_pz": 0.2}
    c = CascadePid()
    divesim.run(sc, controller=c)
    assert c.K_pz == 0.2
    assert c.BG_B == pytest.approx(divesim.run(sc).telemetry.gains["BG_B"], abs=0)  # the vehicle's model
    sim = divesim.Simulation(sc, controller=CascadePid())
    with pytest.raises(ValueError, match=r"K_pz.*\[0, 10\]"):
        sim.set_parameter("K_pz", 11.0)
    with pytest.raises(ValueError, match=r"kind must be"):
        bad = CascadePid()
        bad.parameters = [divesim.Param("K_pz", kind="complex")]
        divesim.run(sc, controller=bad)


def test_bad_returns_and_signals_raise_with_the_time():
    class Text(divesim.Controller):
        def update(self, m, ref, fb, dt):
            return "up"

    with pytest.raises(divesim.ControllerError, match=r"at t = 0 s: TypeError: update\(\) must return"):
        divesim.run(pid_scenario(duration=10), controller=Text())


def test_a_pitch_controller_follows_the_pitch_command():
    class PitchP(divesim.Controller):
        role = "pitch"

        def update(self, m, ref, fb, dt):
            return 2.0 * (m.theta - ref.theta) + 3.0 * m.q

    r = divesim.run("mrac_pitch_0p5rad", controller=PitchP())
    assert r.completed
    assert r.telemetry["pitch_rad"][-1] == pytest.approx(0.149, abs=0.01)  # fin-limited (README)
