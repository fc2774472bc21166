"""The examples of examples/python run (short versions of their studies)."""

import compare_controllers
import monte_carlo
import tune_pid


def test_compare_controllers(capsys):
    compare_controllers.main(["--duration", "200", "--controllers", "pid,backstepping"])
    out = capsys.readouterr().out
    assert "python_pid" in out and "backstepping" in out
    assert "max |dz| = 0 m" in out or "e-1" in out  # the port matches the built-in PID


def test_tune_pid_lowers_the_iae():
    best = tune_pid.main(["--duration", "150", "--maxiter", "6"])
    assert best.nit >= 1 and best.fun < best.start_iae


def test_monte_carlo_writes_its_plot(tmp_path):
    err = monte_carlo.main(["--samples", "6", "--duration", "120", "-o", str(tmp_path)])
    assert len(err) == 6
    assert (tmp_path / "monte_carlo.png").stat().st_size > 10000
