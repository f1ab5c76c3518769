"""A Gymnasium-style environment over safetrack's simulator.

    env = safetrack.Env(scenario, terminate_on_collision=True)
    obs, info = env.reset(seed=3)
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        if terminated or truncated:
            break
    env.run().render("episode.gif")

The interface is Gymnasium's (``reset(seed=, options=)``, ``step`` returning
``(obs, reward, terminated, truncated, info)``, ``action_space`` and
``observation_space`` with ``low``, ``high``, ``shape``, ``sample()``)
without depending on it. The model is the scenario's: Euler-discretized
unicycle, its noise stream and seed, controls clipped to its limits and,
with ``[safety] mode = "on"``, filtered.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Dict, Mapping, Optional, Tuple

import numpy as np

from . import _safetrack

if TYPE_CHECKING:
    from . import Run, Scenario

__all__ = ["Env", "Box"]


class Box:
    """A box of real vectors, shaped as gymnasium.spaces.Box is."""

    def __init__(self, low: Any, high: Any) -> None:
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        self.shape = self.low.shape
        self.dtype = np.dtype(np.float64)
        self._rng = np.random.default_rng()

    def seed(self, seed: Optional[int] = None) -> None:
        self._rng = np.random.default_rng(seed)

    def sample(self) -> np.ndarray:
        """A uniform draw (each unbounded axis: a standard normal)."""
        bounded = np.isfinite(self.low) & np.isfinite(self.high)
        out = self._rng.standard_normal(self.shape)
        out[bounded] = self._rng.uniform(self.low[bounded], self.high[bounded])
        return out

    def contains(self, x: Any) -> bool:
        x = np.asarray(x, dtype=np.float64)
        return (x.shape == self.shape and bool(np.all(x >= self.low))
                and bool(np.all(x <= self.high)))

    def __repr__(self) -> str:
        return f"Box({self.low.tolist()}, {self.high.tolist()})"


class Env:
    """One closed loop of ``scenario``, driven one action at a time.

    Observation: ``[x, y, theta, x_ref, y_ref, theta_ref]`` at the current
    step. Action: ``(v, w)``, clipped to the scenario's limits. Reward:
    minus the stage cost l(e_k, u_k) of the step taken (the scenario's
    [cost]), so the return discounted by ``cost.gamma`` is minus the run's
    ``discounted_cost``. An episode is truncated after the scenario's steps
    and, with ``terminate_on_collision``, terminated on the first state
    inside an obstacle or outside the arena.

    ``reset(seed=s)`` seeds the noise (without a seed: the scenario's first,
    then one more each episode); the start is the scenario's, a pose given
    as ``options={"start": (x, y, theta)}``, or with ``random_start`` a
    collision-free pose drawn uniformly from the free space with that seed.
    """

    metadata: Dict[str, Any] = {"render_modes": []}

    def __init__(self, scenario: Optional["Scenario"] = None, *,
                 terminate_on_collision: bool = False,
                 random_start: bool = False) -> None:
        from . import Scenario
        self.scenario = (scenario or Scenario()).copy()
        self.terminate_on_collision = bool(terminate_on_collision)
        self.random_start = bool(random_start)
        (v_low, v_high), (w_low, w_high) = self.scenario.limits
        self.action_space = Box([v_low, w_low], [v_high, w_high])
        self.observation_space = Box([-np.inf] * 6, [np.inf] * 6)
        self._env = _safetrack._Env(self.scenario._scenario)
        self._next_seed = self.scenario.seed
        self._started = False
        self._done = False

    def reset(self, *, seed: Optional[int] = None,
              options: Optional[Mapping[str, Any]] = None
              ) -> Tuple[np.ndarray, Dict[str, Any]]:
        """Starts an episode; returns ``(observation, info)``."""
        if seed is not None:
            if not isinstance(seed, (int, np.integer)) or seed < 0:
                raise ValueError(f"seed: expected an integer >= 0, found {seed!r}")
            self._next_seed = int(seed)
        seed = self._next_seed
        self._next_seed += 1
        start = (options or {}).get("start")
        if start is not None:
            start = np.asarray(start, dtype=np.float64)
            if start.shape != (3,) or not np.all(np.isfinite(start)):
                raise ValueError("options['start']: expected (x, y, theta), "
                                 f"found {start!r}")
        elif self.random_start:
            start = _safetrack.random_free_starts(self.scenario._scenario, 1,
                                                  seed, 0.0)[0]
        else:
            start = self.scenario.start
        self.action_space.seed(seed)
        self._env.reset(seed, float(start[0]), float(start[1]), float(start[2]))
        self._started = True
        self._done = False
        obs, clearance, step = self._env.current()
        return np.array(obs), {"step": step, "seed": seed,
                               "clearance": clearance,
                               "collision": clearance < 0}

    def step(self, action: Any
             ) -> Tuple[np.ndarray, float, bool, bool, Dict[str, Any]]:
        """Applies ``action = (v, w)``; returns ``(observation, reward,
        terminated, truncated, info)``. ``info`` holds the step, the control
        as applied, the new state's clearance (m) and whether it collides,
        and whether the safety filter changed the control."""
        if not self._started:
            raise RuntimeError("call reset() before step()")
        if self._done:
            raise RuntimeError("the episode has ended: call reset()")
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (2,) or not np.all(np.isfinite(a)):
            raise ValueError(f"action: expected two finite numbers (v, w), "
                             f"found {action!r}")
        obs, cost, clearance, intervened, applied, finished, step = \
            self._env.step(float(a[0]), float(a[1]))
        collision = clearance < 0
        terminated = self.terminate_on_collision and collision
        truncated = finished and not terminated
        self._done = terminated or truncated
        info = {"step": step, "control": np.array(applied),
                "clearance": clearance, "collision": collision,
                "safety_intervened": intervened}
        return np.array(obs), -cost, terminated, truncated, info

    def run(self) -> "Run":
        """The episode so far as a Run (arrays, metrics, save, render)."""
        from . import Run
        if not self._started:
            raise RuntimeError("call reset() before run()")
        return Run(self._env.record())

    def close(self) -> None:
        pass
