"""divesim.render: dive videos and figures by `divesim render`.

The renderer is the graphics module the divesim executable loads (divesim-graphics.so). It plugs
into the command line and takes the engine's symbols from the executable that loads it, so it is
run here as that executable, on the run's telemetry.csv or the scenario's TOML: the same renderer,
the same bytes, and no graphics library in the Python process.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path


def _divesim_executable(given=None) -> str:
    if given:
        return os.fspath(given)
    here = Path(__file__).resolve().parent
    candidates = [
        here.parent.parent / "app" / "divesim",  # build tree: <build>/python/divesim -> <build>/app/divesim
        here.parents[3] / "bin" / "divesim",  # installed: <prefix>/lib/python3/dist-packages/divesim
    ]
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return str(c)
    found = shutil.which("divesim")
    if found:
        return found
    raise FileNotFoundError("divesim.render needs the divesim executable; looked for "
                            + ", ".join(str(c) for c in candidates) + " and divesim on PATH")


def render(source, output, *, camera=None, size=None, t0=None, t1=None, plots=True, divesim_cli=None) -> Path:
    from . import RunResult, Scenario

    output = Path(output)
    output.mkdir(parents=True, exist_ok=True)
    exe = _divesim_executable(divesim_cli)
    args = [exe, "render", "-o", str(output)]
    if camera:
        args += ["--camera", camera]
    if size:
        args += ["--size", size]
    if t0 is not None:
        args += ["--t0", str(t0)]
    if t1 is not None:
        args += ["--t1", str(t1)]
    if not plots:
        args.append("--no-plots")
    args.append("-q")
    with tempfile.TemporaryDirectory(prefix="divesim-render-") as tmp:
        if isinstance(source, RunResult):
            csv = Path(tmp) / "telemetry.csv"
            source.telemetry.write_csv(str(csv))
            args += ["--from", str(csv)]
        elif isinstance(source, Scenario):
            toml = Path(tmp) / f"{source.name}.toml"
            toml.write_text(source.to_toml())
            args.insert(2, str(toml))
        elif str(source).endswith(".csv"):
            args += ["--from", os.fspath(source)]
        else:
            args.insert(2, os.fspath(source))
        done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"divesim render failed (exit {done.returncode}):\n{done.stderr.strip()}")
    return output
