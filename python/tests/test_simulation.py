"""divesim.Simulation: stepped from Python, edited between steps as the GUI does."""

import pytest

import divesim


def test_stepping_to_the_end_gives_the_run():
    sc = divesim.load_scenario("default")
    sc.duration = 100
    sim = divesim.Simulation(sc)
    assert sim.time == 0 and sim.status == "running" and sim.control_ticks == 5000
    assert sim.step() == "running" and sim.time == pytest.approx(0.02)
    sim.step(499)
    assert sim.control_tick == 500 and sim.time == pytest.approx(10.0)
    s = sim.state
    assert s["t_s"] == pytest.approx(10.0) and 5.0 < s["z_m"] < 6.0 and "inner.theta_m[rad]" in s
    assert sim.run() == "finished"
    assert sim.step(10) == "finished"
    assert sim.telemetry().to_csv() == divesim.run(sc).telemetry.to_csv()
    sim.reset()
    assert sim.time == 0 and len(sim.telemetry()) == 1


def test_references_and_parameters_change_between_steps():
    sc = divesim.load_scenario("backstepping_3m")
    sc.duration = 60
    sim = divesim.Simulation(sc)
    sim.step(1000)  # 20 s
    assert sim.get_parameter("k_z") == 0.05
    sim.set_parameter("k_z", 0.08)
    assert sim.parameters["k_z"] == 0.08
    sim.set_reference(depth=6.0, speed=0.6)
    sim.step(1)
    s = sim.state
    assert s["depth_ref_m"] == 6.0 and s["speed_ref_m_s"] == 0.6
    sim.run()
    t = sim.telemetry()
    before = t["depth_ref_m"][t["t_s"] < 20.0]
    assert (before != 6.0).all() and t["depth_ref_m"][-1] == 6.0
    with pytest.raises(ValueError, match="k_z"):
        sim.set_parameter("k_z", -1.0)
    with pytest.raises(ValueError, match="unknown parameter 'kz'|'kz'"):
        sim.set_parameter("kz", 1.0)
    with pytest.raises(ValueError, match="reference.speed"):
        sim.set_reference(speed=-1.0)


def test_an_open_loop_scenario_has_no_controller_to_edit():
    sim = divesim.Simulation("stern_plus40")
    with pytest.raises(ValueError, match="open loop"):
        sim.set_parameter("k", 1.0)
    with pytest.raises(ValueError, match="open loop"):
        divesim.run("stern_plus40", controller=divesim.Controller())


def test_a_controller_error_while_stepping_keeps_the_telemetry():
    class Late(divesim.Controller):
        def update(self, m, ref, fb, dt):
            if m.t > 3.0:
                raise RuntimeError("late")
            return 0.0

    sc = divesim.load_scenario("default")
    sim = divesim.Simulation(sc, controller=Late())
    with pytest.raises(divesim.ControllerError, match=r"at t = 3.02 s: RuntimeError: late"):
        sim.step(1000)
    assert sim.telemetry()["t_s"][-1] == pytest.approx(3.0)
    with pytest.raises(RuntimeError, match="has stopped"):
        sim.step()


def test_ctrl_c_interrupts_a_run():
    """SIGINT during a long run raises KeyboardInterrupt (the run looks for it every 2000 control ticks)."""
    import subprocess
    import sys

    code = """
import os, signal, threading, divesim
sc = divesim.load_scenario("stern_plus40")
sc.duration = 30000  # about 50 times the time to the signal
threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT)).start()
try:
    divesim.run(sc)
    print("finished")
except KeyboardInterrupt:
    print("interrupted")
"""
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.stdout.strip() == "interrupted", done.stdout + done.stderr
