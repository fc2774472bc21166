# Type stub of the divesim package (python/divesim/__init__.py, the compiled _core), for editors.
from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import Any, Iterator, NamedTuple, Sequence

import numpy as np
import numpy.typing as npt

_PathLike = str | PathLike[str]


class Measurement:
    """What a controller is told about the vehicle; refilled at every tick (copy() keeps one)."""
    t: float
    x: float
    y: float
    z: float
    phi: float
    theta: float
    psi: float
    u: float
    v: float
    w: float
    p: float
    q: float
    r: float
    z_dot: float
    def copy(self) -> Measurement: ...

class Reference:
    """What the controller is asked to follow."""
    z: float
    z_dot: float
    z_ddot: float
    theta: float
    u: float
    def copy(self) -> Reference: ...

class ActuatorFeedback:
    """What the stern plane did with the previous command."""
    stern_saturated: bool
    stern_applied: float
    def copy(self) -> ActuatorFeedback: ...

class Output:
    """A controller's command."""
    stern: float
    theta_cmd: float
    def __init__(self, stern: float, theta_cmd: float = 0.0) -> None: ...

@dataclass(frozen=True)
class Param:
    """A declared controller parameter (checked against [min, max] and kind when set)."""
    name: str
    unit: str = "-"
    description: str = ""
    min: float = ...
    max: float = ...
    kind: str = "real"

@dataclass(frozen=True)
class Signal:
    """A declared controller signal; telemetry column 'name[unit]'."""
    name: str
    unit: str = "-"
    description: str = ""

class Controller:
    """Base class of a controller written in Python."""
    role: str
    parameters: list[Param]
    signals: list[Signal]
    @property
    def name(self) -> str: ...
    def reset(self) -> None: ...
    def update(self, m: Measurement, ref: Reference, fb: ActuatorFeedback,
               dt: float) -> float | tuple[float, float] | Output: ...
    def signal_values(self) -> Sequence[float]: ...

class ControllerError(RuntimeError):
    """A Python controller raised; .result holds the run up to then."""
    result: RunResult | None

class Telemetry:
    """A run's samples: read-only float64 arrays by telemetry.csv column name."""
    def __getitem__(self, column: str) -> npt.NDArray[np.float64]: ...
    def __len__(self) -> int: ...
    def __contains__(self, column: str) -> bool: ...
    def __iter__(self) -> Iterator[str]: ...
    def keys(self) -> list[str]: ...
    def as_dict(self) -> dict[str, npt.NDArray[np.float64]]: ...
    scenario: str
    controller: str
    gains: dict[str, float]
    signal_names: list[str]
    complete: bool
    stop_reason: str
    def to_csv(self) -> str: ...
    def write_csv(self, path: _PathLike) -> None: ...

def read_telemetry(path: _PathLike) -> Telemetry: ...

class RunResult:
    """What divesim.run gives back."""
    telemetry: Telemetry
    metrics: dict[str, Any]
    completed: bool
    stop_reason: str
    wall_s: float
    def metrics_json(self) -> str: ...
    def write(self, dir: _PathLike) -> None: ...

class Scenario:
    """A scenario, edited by its file's dotted keys with the file's checks."""
    def __getitem__(self, key: str) -> Any: ...
    def __setitem__(self, key: str, value: Any) -> None: ...
    def __delitem__(self, key: str) -> None: ...
    def __contains__(self, key: str) -> bool: ...
    def get(self, key: str, default: Any = None) -> Any: ...
    def update(self, values: dict[str, Any]) -> None: ...
    def copy(self) -> Scenario: ...
    def to_toml(self) -> str: ...
    name: str
    @property
    def description(self) -> str: ...
    @property
    def source(self) -> str: ...
    duration: float
    seed: int
    controller: str | None
    params: dict[str, float]
    def set_param(self, name: str, value: float) -> None: ...
    speed: float | None
    depth_reference: list[dict[str, float]]
    pitch_reference: list[dict[str, float]]
    @property
    def vehicle(self) -> dict[str, Any]: ...
    environment: dict[str, Any]

class ScenarioInfo(NamedTuple):
    name: str
    description: str
    path: str

class ControllerInfo(NamedTuple):
    name: str
    summary: str
    role: str
    parameters: dict[str, dict[str, Any]]
    signals: list[Signal]

def load_scenario(name_or_path: _PathLike) -> Scenario: ...
def scenario_from_toml(text: str, base_dir: _PathLike = ".") -> Scenario: ...
def scenarios() -> list[ScenarioInfo]: ...
def controllers() -> list[ControllerInfo]: ...
def controller_info(name: str) -> ControllerInfo: ...
def run(scenario: Scenario | _PathLike, controller: Any = None) -> RunResult: ...

class Simulation:
    """A scenario's simulation stepped from Python."""
    controller: Any
    def __init__(self, scenario: Scenario | _PathLike, controller: Any = None) -> None: ...
    def step(self, n: int = 1) -> str: ...
    def run(self) -> str: ...
    def reset(self) -> None: ...
    @property
    def time(self) -> float: ...
    @property
    def control_tick(self) -> int: ...
    @property
    def control_ticks(self) -> int: ...
    @property
    def status(self) -> str: ...
    @property
    def stop_reason(self) -> str: ...
    @property
    def state(self) -> dict[str, float]: ...
    def telemetry(self) -> Telemetry: ...
    def result(self) -> RunResult: ...
    @property
    def parameters(self) -> dict[str, float]: ...
    def get_parameter(self, name: str) -> float: ...
    def set_parameter(self, name: str, value: float) -> None: ...
    def set_reference(self, *, depth: float | None = None, pitch: float | None = None,
                      speed: float | None = None) -> None: ...

class SweepResult(NamedTuple):
    runs: dict[str, npt.NDArray[Any]]
    envelopes: dict[str, dict[str, Any]]
    summary: dict[str, Any] | None
    run_count: int

def linearize(scenario: Scenario | _PathLike) -> dict[str, Any]: ...
def sweep(definition: _PathLike, threads: int = 0, runs: int | None = None) -> SweepResult: ...
def render(source: RunResult | Scenario | _PathLike, output: _PathLike, *, camera: str | None = None,
           size: str | None = None, t0: float | None = None, t1: float | None = None, plots: bool = True,
           divesim_cli: _PathLike | None = None) -> Path: ...

class Box:
    low: npt.NDArray[np.float64]
    high: npt.NDArray[np.float64]
    shape: tuple[int, ...]
    def sample(self, rng: np.random.Generator | None = None) -> npt.NDArray[np.float64]: ...
    def contains(self, x: Any) -> bool: ...

class DepthEnv:
    """Gymnasium-style depth-control environment; the action is the stern command [rad]."""
    observation_space: Box
    action_space: Box
    action_period: float
    def __init__(self, scenario: Scenario | str = "default", *, action_period: float = 0.2,
                 target_change: tuple[float, float] = (3.0, 10.0), max_time: float | None = None,
                 effort: float = 0.0) -> None: ...
    def reset(self, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[npt.NDArray[np.float64], dict[str, Any]]: ...
    def step(self, action: Any) -> tuple[npt.NDArray[np.float64], float, bool, bool, dict[str, Any]]: ...
    def close(self) -> None: ...
