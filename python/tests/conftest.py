"""Shared fixtures of the Python API's tests (registered in ctest by python/CMakeLists.txt, which
sets PYTHONPATH to the build tree's package and DIVESIM_CLI to the divesim executable)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "python"
sys.path.insert(0, str(EXAMPLES))


@pytest.fixture(scope="session")
def divesim_cli():
    exe = os.environ.get("DIVESIM_CLI")
    if not exe or not Path(exe).is_file():
        pytest.fail("DIVESIM_CLI must name the divesim executable (ctest sets it)")
    return exe


@pytest.fixture
def cli_run(divesim_cli, tmp_path):
    """Runs `divesim run SCENARIO -o DIR` and returns DIR."""

    def run(scenario, name="cli"):
        out = tmp_path / name
        done = subprocess.run([divesim_cli, "run", str(scenario), "-o", str(out), "-q"], capture_output=True,
                              text=True)
        assert done.returncode in (0, 3), done.stderr
        return out

    return run
