"""Controllers written in Python: the declarations and the base class (docs/python.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Param:
    """A tunable parameter a controller declares, as a C++ controller's ParamInfo.

    Set through the scenario's [control.params], Simulation.set_parameter or the GUI-style edits,
    each value is checked against [min, max] (and kind) with the C++ messages, then written to the
    controller's attribute of the same name.
    """

    name: str
    unit: str = "-"
    description: str = ""
    min: float = -math.inf
    max: float = math.inf
    kind: str = "real"  # "real", "integer" or "flag"


@dataclass(frozen=True)
class Signal:
    """An internal signal a controller declares; recorded as the telemetry column 'name[unit]'."""

    name: str
    unit: str = "-"
    description: str = ""


class Controller:
    """Base class of a controller written in Python (optional: any object with update() will do).

    A subclass sets ``name``, ``role`` ("depth": follows the depth reference, or "pitch": follows
    the pitch command), ``parameters`` (a list of Param, each with an attribute of its name holding
    its value) and ``signals`` (a list of Signal), and implements::

        update(m, ref, fb, dt) -> stern [rad]  (or (stern, theta_cmd), or divesim.Output)

    with m a divesim.Measurement, ref a divesim.Reference, fb a divesim.ActuatorFeedback and dt
    the control period [s] -- exactly what a C++ controller gets, at the control rate -- and,
    with signals, ``signal_values()`` returning their current values in order. ``reset()`` puts
    it back to its initial state (called when a run starts).
    """

    role = "depth"
    parameters: list = []
    signals: list = []

    @property
    def name(self) -> str:
        return type(self).__name__

    def reset(self) -> None:
        pass

    def update(self, m, ref, fb, dt):
        raise NotImplementedError("a Controller implements update(m, ref, fb, dt)")

    def signal_values(self):
        return ()


class ControllerError(RuntimeError):
    """A Python controller raised: the run stopped at that control tick.

    The message names the controller and the simulation time; ``result`` holds the run up to then
    (a divesim.RunResult with completed False and the telemetry so far), and ``__cause__`` is the
    controller's own exception.
    """

    result = None
