"""DepthEnv: a reset/step environment in the Gymnasium style for learning depth control.

It follows Gymnasium's Env interface (reset(seed) -> obs, info; step(action) -> obs, reward,
terminated, truncated, info; observation_space and action_space with bounds) without depending on
gymnasium. The agent's action is the stern-plane command; it reaches the simulation as a Python
controller's output, so it passes through the same actuator limits, rates and lag as any
controller's.
"""

from __future__ import annotations

import math

import numpy as np

from ._controller import Controller


class Box:
    """A box in R^n, as gymnasium.spaces.Box: low and high bounds (float64 arrays)."""

    def __init__(self, low, high):
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        self.shape = self.low.shape
        self.dtype = np.float64

    def sample(self, rng=None) -> np.ndarray:
        rng = rng if rng is not None else np.random.default_rng()
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return rng.uniform(low, high)

    def contains(self, x) -> bool:
        x = np.asarray(x, dtype=np.float64)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self) -> str:
        return f"Box(low={self.low.tolist()}, high={self.high.tolist()})"


class _HeldAction(Controller):
    name = "python_agent"
    role = "depth"

    def __init__(self):
        self.action = 0.0

    def reset(self):
        self.action = 0.0

    def update(self, m, ref, fb, dt):
        return self.action


class DepthEnv:
    """Depth changes of a closed-loop scenario, driven by an agent's stern-plane commands.

    Each episode starts from the scenario's initial state with a depth target drawn uniformly in
    `target_change` [m] below (or above, for negative values) the initial depth; the scenario's
    seed is the episode's seed (sensor noise, uncertainty). One step holds the action for
    `action_period` seconds (a whole number of control ticks).

    observation: [depth error z - z_ref [m], heave w [m/s], pitch theta [rad], pitch rate q
    [rad/s], surge u [m/s]]; action: [stern command [rad]] within the stern plane's limit.
    reward: -(|z - z_ref| + effort * stern^2) * action_period. terminated: the run failed
    (surfaced, diverged); truncated: the scenario's duration (or max_time) is reached.
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario="default", *, action_period: float = 0.2, target_change=(3.0, 10.0),
                 max_time=None, effort: float = 0.0):
        from . import Scenario, load_scenario

        base = scenario.copy() if isinstance(scenario, Scenario) else load_scenario(scenario)
        if base.controller is None:
            raise ValueError(f"DepthEnv needs a closed-loop scenario ([control], [reference]); "
                             f"'{base.name}' is open loop")
        if max_time is not None:
            base.duration = max_time
        self._base = base
        period = 1.0 / base["physics.control_rate_hz"]
        self._ticks = max(1, round(action_period / period))
        self.action_period = self._ticks * period
        self.target_change = tuple(target_change)
        self.effort = effort
        limit = math.radians(base["actuators.stern.limit_deg"])
        self.action_space = Box([-limit], [limit])
        self.observation_space = Box([-np.inf, -np.inf, -math.pi, -np.inf, -np.inf],
                                     [np.inf, np.inf, math.pi, np.inf, np.inf])
        self._controller = _HeldAction()
        self._sim = None
        self.np_random = np.random.default_rng()

    def _observe(self) -> np.ndarray:
        s = self._sim.state
        return np.array([s["z_m"] - s["depth_ref_m"], s["w_m_s"], s["pitch_rad"], s["q_rad_s"], s["u_m_s"]])

    def reset(self, seed=None, options=None):
        from . import Simulation

        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        sc = self._base.copy()
        sc.seed = int(self.np_random.integers(1, 2**62))
        lo, hi = self.target_change
        start = sc["initial.position_m"][2]
        target = max(0.5, start + float(self.np_random.uniform(lo, hi)))
        sc.depth_reference = [(0.0, target)]
        self._sim = Simulation(sc, self._controller)
        return self._observe(), {"t": self._sim.time, "target_depth_m": target}

    def step(self, action):
        if self._sim is None:
            raise RuntimeError("DepthEnv.step before reset")
        a = float(np.clip(np.asarray(action, dtype=np.float64).reshape(-1)[0], self.action_space.low[0],
                          self.action_space.high[0]))
        self._controller.action = a
        status = self._sim.step(self._ticks)
        obs = self._observe()
        reward = -(abs(obs[0]) + self.effort * a * a) * self.action_period
        terminated = status == "failed"
        truncated = status == "finished"
        info = {"t": self._sim.time}
        if terminated:
            info["stop_reason"] = self._sim.stop_reason
        return obs, reward, terminated, truncated, info

    def close(self):
        self._sim = None
