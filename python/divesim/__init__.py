"""DiveSim from Python: run, script and extend the depth-control simulator (docs/python.md).

    import divesim
    sc = divesim.load_scenario("default")
    sc.duration = 400
    r = divesim.run(sc)
    print(r.metrics["t90_s"], r.telemetry["z_m"][-1])

Everything calls the C++ engine the ``divesim`` command uses (the same scenario reader, simulation
loop, controllers, metrics and sweep runner), so a run from Python gives the bytes ``divesim run``
writes.
"""

from __future__ import annotations

import json
import os
from collections import namedtuple
from pathlib import Path

from . import _core
from ._controller import Controller, ControllerError, Param, Signal
from ._core import ActuatorFeedback, Measurement, Output, Reference, RunResult, Telemetry, read_telemetry

# Installed: <prefix>/lib/python3/dist-packages/divesim, with the data in <prefix>/share/divesim.
# From the build tree the engine finds the source tree's assets/ by itself.
_share = Path(__file__).resolve().parents[4] / "share" / "divesim"
if (_share / "assets").is_dir():
    _core._set_data_root(str(_share))

__all__ = [
    "ActuatorFeedback", "Box", "Controller", "ControllerError", "ControllerInfo", "DepthEnv", "Measurement",
    "Output", "Param", "Reference", "RunResult", "Scenario", "ScenarioInfo", "Signal", "Simulation",
    "SweepResult", "Telemetry", "controller_info", "controllers", "load_scenario", "read_telemetry",
    "linearize", "render", "run", "scenario_from_toml", "scenarios", "sweep",
]

ScenarioInfo = namedtuple("ScenarioInfo", "name description path")
ScenarioInfo.__doc__ = "A shipped scenario: its name, one-line description and file."
ControllerInfo = namedtuple("ControllerInfo", "name summary role parameters signals")
ControllerInfo.__doc__ = ("A registered controller: name, summary, role ('depth', 'pitch' or 'depth_outer'), "
                          "parameters (Param with a 'default' attached as a dict of defaults) and signals.")


def _flatten(table: dict, prefix: str = "") -> dict:
    out = {}
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(_flatten(value, name + "."))
        else:
            out[name] = value
    return out


def _nest(flat: dict) -> dict:
    out: dict = {}
    for name, value in flat.items():
        parts = name.split(".")
        table = out
        for part in parts[:-1]:
            table = table.setdefault(part, {})
        table[parts[-1]] = value
    return out


class Scenario:
    """A scenario, editable from Python (docs/scenario-format.md has its keys).

    Items are the file's dotted keys, in its units: ``sc["vehicle.delta_weight_N"] = 22.4``,
    ``sc["physics.control_rate_hz"]``, ``del sc["environment.current"]``. Every edit is checked by
    the scenario reader, as a file is: a bad value raises ValueError naming the key, and leaves the
    scenario as it was. The properties below are shortcuts for the common edits.
    """

    def __init__(self, handle: "_core._Scenario"):
        self._h = handle

    # Items: the file's keys.
    def __getitem__(self, key: str):
        return self._h.get(key)

    def __setitem__(self, key: str, value) -> None:
        self._h.set(key, value)

    def __delitem__(self, key: str) -> None:
        self._h.unset(key)

    def __contains__(self, key: str) -> bool:
        return self._h.contains(key)

    def get(self, key: str, default=None):
        """The value at a dotted key, or default when the scenario has no such key."""
        return self._h.get(key) if self._h.contains(key) else default

    def update(self, values: dict) -> None:
        """Sets several dotted keys, one after the other."""
        for key, value in values.items():
            self._h.set(key, value)

    def copy(self) -> "Scenario":
        """An independent copy."""
        return Scenario(self._h.copy())

    def to_toml(self) -> str:
        """The resolved scenario as TOML (what `divesim run` writes as scenario.toml); loading it
        gives the same scenario and the same run."""
        return self._h.to_toml()

    def __repr__(self) -> str:
        return f"<divesim.Scenario '{self.name}': {self.description}>"

    # Shortcuts.
    @property
    def name(self) -> str:
        return self._h.name

    @name.setter
    def name(self, value: str) -> None:
        self._h.set("name", value)

    @property
    def description(self) -> str:
        return self._h.description

    @property
    def source(self) -> str:
        """The file the scenario was loaded from."""
        return str(self._h.source)

    @property
    def duration(self) -> float:
        """duration_s [s]."""
        return self._h.duration

    @duration.setter
    def duration(self, seconds: float) -> None:
        self._h.set("duration_s", seconds)

    @property
    def seed(self) -> int:
        return self._h.seed

    @seed.setter
    def seed(self, value: int) -> None:
        self._h.set("seed", int(value))

    @property
    def controller(self):
        """The registered controller's name ([control] controller), None when open loop. Setting it
        starts from the new controller's defaults (its [control.params] are cleared), as the GUI."""
        return self._h.controller

    @controller.setter
    def controller(self, name: str) -> None:
        control = self._h.get("control") if self._h.contains("control") else {}
        control["controller"] = name
        control["params"] = {}
        self._h.set("control", control)

    @property
    def params(self) -> dict:
        """[control.params] by the registry's names ("K_pz", "inner.gamma"); a copy."""
        return dict(self._h.params)

    @params.setter
    def params(self, values: dict) -> None:
        self._h.set("control.params", _nest(dict(values)))

    def set_param(self, name: str, value: float) -> None:
        """Sets one controller parameter by its registry name (checked against its range)."""
        self._h.set("control.params." + name, value)

    @property
    def speed(self):
        """The surge-speed reference [m/s] ([reference] speed_m_s), None when not given."""
        return self.get("reference.speed_m_s")

    @speed.setter
    def speed(self, value: float) -> None:
        self._h.set("reference.speed_m_s", value)

    @property
    def depth_reference(self) -> list:
        """[[reference.depth]] as a list of dicts {t_s, depth_m[, rate_m_s]}."""
        return self.get("reference.depth", [])

    @depth_reference.setter
    def depth_reference(self, points) -> None:
        self._h.set("reference.depth", [_depth_point(p) for p in points])

    @property
    def pitch_reference(self) -> list:
        """[[reference.pitch]] as a list of dicts {t_s, pitch_deg}."""
        return self.get("reference.pitch", [])

    @pitch_reference.setter
    def pitch_reference(self, points) -> None:
        self._h.set("reference.pitch", [p if isinstance(p, dict) else {"t_s": p[0], "pitch_deg": p[1]}
                                        for p in points])

    @property
    def vehicle(self) -> dict:
        """[vehicle]: the vehicle file and the scenario's overrides of it."""
        return self._h.get("vehicle")

    @property
    def environment(self) -> dict:
        """[environment] (current, waves), {} when still water."""
        return self.get("environment", {})

    @environment.setter
    def environment(self, table: dict) -> None:
        if self._h.contains("environment"):
            self._h.unset("environment")
        if table:
            self._h.set("environment", table)


def _depth_point(p) -> dict:
    if isinstance(p, dict):
        return p
    point = {"t_s": p[0], "depth_m": p[1]}
    if len(p) > 2 and p[2] is not None:
        point["rate_m_s"] = p[2]
    return point


def _scenario(scenario) -> "_core._Scenario":
    if isinstance(scenario, Scenario):
        return scenario._h
    if isinstance(scenario, (str, os.PathLike)):
        return _core._Scenario.load(os.fspath(scenario))
    raise TypeError(f"expected a divesim.Scenario, a scenario name or a path, got {type(scenario).__name__}")


def load_scenario(name_or_path) -> Scenario:
    """A scenario file, or a shipped scenario by name ("default", "fuzzy_mrac_10m"), as
    `divesim run` takes it. ValueError with file:line:column and the key when it is not valid."""
    return Scenario(_core._Scenario.load(os.fspath(name_or_path)))


def scenario_from_toml(text: str, base_dir=".") -> Scenario:
    """A scenario from TOML text; base_dir resolves the relative paths it names."""
    return Scenario(_core._Scenario.from_toml(text, os.fspath(base_dir)))


def scenarios() -> list:
    """The shipped scenarios (`divesim scenarios`), as ScenarioInfo(name, description, path)."""
    out = []
    for path in _core._shipped_scenarios():
        h = _core._Scenario.load(path)
        out.append(ScenarioInfo(h.name, h.description, path))
    return out


def controllers() -> list:
    """The registered controllers (`divesim controllers`), as ControllerInfo."""
    return [controller_info(name) for name, _, _ in _core._registered_controllers()]


def controller_info(name: str) -> ControllerInfo:
    """A registered controller's declarations: its Params (with defaults) and Signals."""
    summary = role = None
    for n, s, r in _core._registered_controllers():
        if n == name:
            summary, role = s, r
    params, signals = _core._controller_declarations(name)
    return ControllerInfo(name, summary, role,
                          {p[0]: dict(zip(("unit", "description", "min", "max", "kind", "default"), p[1:]))
                           for p in params},
                          [Signal(*s) for s in signals])


def run(scenario, controller=None) -> RunResult:
    """Runs a scenario to its end (or its first failure), as `divesim run`.

    scenario: a Scenario, a shipped scenario's name or a file. controller: a Python controller
    (divesim.Controller) in place of the scenario's registered one; None runs the scenario as it
    is. The GIL is released while the simulation runs. A Python controller's exception stops the
    run and raises ControllerError (its .result holds the telemetry so far); a run that stops
    early otherwise (a NaN command, divergence) returns with completed False and its stop_reason.
    """
    return _core._run(_scenario(scenario), controller)


def linearize(scenario) -> dict:
    """The scenario's vehicle linearised at its speed and depth, as `divesim linearize` does it: the
    trim, the transfer functions stern -> pitch, stern -> depth and rudder -> yaw rate (gain, poles,
    zeros, coefficients) and a linear controller's loop margins. The dict is the command's
    linearization.json (without the Bode figure); its "report" entry is the text the command prints.
    ValueError when the scenario has no forward speed to trim about."""
    text, report = _core._linearize(_scenario(scenario))
    result = json.loads(text)
    result["report"] = report
    return result


class Simulation:
    """A scenario's simulation stepped from Python, one control tick at a time or many.

    Between steps the controller's parameters and the references can be changed (as the GUI's
    sliders do); the telemetry records what happened.
    """

    def __init__(self, scenario, controller=None):
        self._s = _core._Simulation(_scenario(scenario), controller)
        self.controller = controller

    def step(self, n: int = 1) -> str:
        """Advances n control ticks (fewer at the end or a failure); returns the status,
        "running", "finished" or "failed". ControllerError when a Python controller raised."""
        return self._s.step(n)

    def run(self) -> str:
        """Advances to the end (or the first failure)."""
        return self._s.run()

    def reset(self) -> None:
        """Back to t = 0 (the edits of references and parameters stay)."""
        self._s.reset()

    @property
    def time(self) -> float:
        """Simulation time [s]."""
        return self._s.time

    @property
    def control_tick(self) -> int:
        return self._s.control_tick

    @property
    def control_ticks(self) -> int:
        """Control ticks of the whole run."""
        return self._s.control_ticks

    @property
    def status(self) -> str:
        return self._s.status

    @property
    def stop_reason(self) -> str:
        return self._s.stop_reason

    @property
    def state(self) -> dict:
        """The state now, by telemetry column name: position, attitude, velocities, commands,
        applied actuators, references and the controller's signals."""
        return self._s.state

    def telemetry(self) -> Telemetry:
        """The samples recorded so far (a copy)."""
        return self._s.telemetry()

    def result(self) -> RunResult:
        """The run so far as a RunResult (metrics, write())."""
        return self._s.result()

    @property
    def parameters(self) -> dict:
        """The controller's parameters now."""
        return self._s.parameters()

    def get_parameter(self, name: str) -> float:
        return self._s.get_parameter(name)

    def set_parameter(self, name: str, value: float) -> None:
        """Changes a controller parameter from the next control tick on (ValueError out of range)."""
        self._s.set_parameter(name, value)

    def set_reference(self, *, depth=None, pitch=None, speed=None) -> None:
        """From now on, a new depth [m], pitch [rad] or speed [m/s] reference (a step)."""
        self._s.set_reference(depth=depth, pitch=pitch, speed=speed)


SweepResult = namedtuple("SweepResult", "runs envelopes summary run_count")
SweepResult.__doc__ = ("A sweep's results: runs (the run table, runs.csv's columns, as arrays), envelopes "
                       "(per case id: t_s, depth_ref_m and the depth_m / pitch_rad bands min, p05, p50, "
                       "p95, max as arrays), summary (summary.json as a dict; None for a partial sweep) "
                       "and run_count (all the sweep's runs).")


def sweep(definition, threads: int = 0, runs=None) -> SweepResult:
    """Runs a sweep file (docs/sweeps.md) on `threads` C++ threads (0: one per core), all of its
    runs or the first `runs`, and returns the run table and envelopes as NumPy arrays. The runs
    are those of `divesim sweep`: the same seeds, the same records."""
    table, envelopes, summary, count = _core._sweep(os.fspath(definition), threads, runs)
    return SweepResult(table, envelopes, summary, count)


def render(source, output, *, camera=None, size=None, t0=None, t1=None, plots=True, divesim_cli=None) -> Path:
    """A dive video (dive.mp4) and the thesis' figures in the folder output, from a RunResult, a
    telemetry.csv file, a Scenario or a scenario name (simulated first), by `divesim render`: the
    executable beside the package (build tree, install prefix) or on PATH, or divesim_cli. camera:
    chase, side, orbit or fixed; size: "WIDTHxHEIGHT"; t0, t1: the span shown [s]; plots: the
    figures too. RuntimeError with the command's message when it fails."""
    from ._render import render as _render
    return _render(source, output, camera=camera, size=size, t0=t0, t1=t1, plots=plots, divesim_cli=divesim_cli)


from ._env import Box, DepthEnv  # noqa: E402  (uses Simulation above)
