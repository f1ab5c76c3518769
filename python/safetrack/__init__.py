"""safetrack from Python: scenarios, closed-loop runs and their arrays.

    import safetrack
    scenario = safetrack.Scenario(overrides={"cec.horizon": 20})
    run = safetrack.simulate(scenario, controller="cec", seed=3)
    run.states          # (N + 1, 3) NumPy array of x, y, theta
    run.metrics         # the keys of metrics.json
    run.save("out/py")  # trajectory.csv, metrics.json, scenario.toml, plan.csv

A controller may be a Python function ``f(state, reference, k) -> (v, w)``
with NumPy arrays ``(x, y, theta)`` in; its output is clipped to the limits
and filtered as the simulator does for the built-in ones. Errors raise
``ValueError`` (bad keys and values, with the command line's messages) or
``FileNotFoundError``; an exception raised by a controller propagates.
"""
from __future__ import annotations

import json
import math
import os
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _safetrack

__all__ = ["Scenario", "Run", "simulate", "snapshot"]

ControllerFunction = Callable[[np.ndarray, np.ndarray, int], Tuple[float, float]]


def _toml_value(value: Any) -> str:
    """A Python value as TOML text, as --set takes it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        value = float(value)
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {type(value).__name__} as a scenario value")


class Scenario:
    """One whole experiment, as the command line reads it.

    ``Scenario()`` is the embedded default (assets/scenarios/pr3.toml);
    ``Scenario("my.toml")`` a file on top of it. ``overrides`` maps
    ``section.key`` paths to values, applied in order as ``--set`` is.
    """

    def __init__(self, path: Optional[Union[str, os.PathLike]] = None,
                 overrides: Optional[Mapping[str, Any]] = None) -> None:
        if path is None:
            self._scenario = _safetrack.default_scenario()
        else:
            path = os.fspath(path)
            if not os.path.exists(path):
                raise FileNotFoundError(f"{path}: no such scenario file")
            self._scenario = _safetrack.load_scenario(path)
        for key, value in (overrides or {}).items():
            self.set(key, value)

    def set(self, key: str, value: Any) -> "Scenario":
        """Sets ``section.key`` (validated as ``--set`` is); returns self."""
        self._scenario.apply(f"{key}={_toml_value(value)}")
        return self

    def copy(self) -> "Scenario":
        other = Scenario.__new__(Scenario)
        other._scenario = self._scenario.copy()
        return other

    @property
    def name(self) -> str:
        return self._scenario.name

    @property
    def steps(self) -> int:
        """Steps k with k dt < duration."""
        return self._scenario.steps

    @property
    def dt(self) -> float:
        return self._scenario.dt

    def to_toml(self) -> str:
        """The fully resolved scenario, as ``scenario.toml`` holds it."""
        return self._scenario.to_toml()

    def __repr__(self) -> str:
        return f"Scenario(name={self.name!r}, steps={self.steps}, dt={self.dt})"


class Run:
    """A simulated closed loop: arrays, metrics, and its run folder."""

    def __init__(self, run: Any) -> None:
        self._run = run

    @property
    def states(self) -> np.ndarray:
        """(N + 1, 3): x, y, theta at every step, the start first."""
        return self._run.states

    @property
    def references(self) -> np.ndarray:
        """(N + 1, 3): the reference pose at every step."""
        return self._run.references

    @property
    def controls(self) -> np.ndarray:
        """(N, 2): v, w as applied (clipped and filtered)."""
        return self._run.controls

    @property
    def requested(self) -> np.ndarray:
        """(N, 2): v, w as the controller returned them."""
        return self._run.requested

    @property
    def times(self) -> np.ndarray:
        """(N + 1,): seconds."""
        return self._run.times

    @property
    def metrics(self) -> dict:
        """The run's metrics, the keys and values of metrics.json."""
        return json.loads(self._run.metrics_json())

    @property
    def scenario(self) -> Scenario:
        scenario = Scenario.__new__(Scenario)
        scenario._scenario = self._run.scenario
        return scenario

    def save(self, folder: Union[str, os.PathLike]) -> Sequence[str]:
        """Writes trajectory.csv, metrics.json, scenario.toml (and plan.csv
        when the controller plans) into ``folder``, byte for byte what
        ``safetrack run --no-gif --no-report`` writes; returns their names.
        """
        return self._run.save(os.fspath(folder))

    def render(self, out: Union[str, os.PathLike], *, step: Optional[int] = None,
               size: Optional[str] = None, fps: Optional[float] = None,
               stride: Optional[int] = None) -> Sequence[str]:
        """Draws the run's top view as ``safetrack render`` draws its folder:
        a GIF for a ``.gif`` path, else a folder of PNG frames, or with
        ``step`` the one frame of that step as PNG. ``size`` is ``"WxH"``;
        ``fps`` and ``stride`` as ``render.fps`` and ``render.stride``.
        Returns the files written. The GIL is released while it draws.
        """
        if step is not None and (not isinstance(step, (int, np.integer)) or step < 0):
            raise ValueError(f"step: expected an integer >= 0, found {step!r}")
        if self._run.scenario.view == "3d":
            raise ValueError("the 3D view is not drawn from Python yet; "
                             "use safetrack render --view 3d on the saved run")
        return self._run.render(os.fspath(out), -1 if step is None else int(step),
                                size or "", float(fps or 0), int(stride or 0))

    def __repr__(self) -> str:
        return f"Run(steps={len(self.controls)}, controller={self.metrics['controller']!r})"


def simulate(scenario: Optional[Scenario] = None,
             controller: Union[str, ControllerFunction] = "cec",
             *, seed: Optional[int] = None, noise: Optional[str] = None,
             steps: Optional[int] = None, measure_time: bool = False) -> Run:
    """Simulates one closed loop of ``scenario`` (default: the embedded one).

    ``controller`` is ``"cec"``, ``"p"`` or ``"gpi"`` (as ``--controller``)
    or a function ``f(state, reference, k) -> (v, w)``. ``seed``, ``noise``
    (``"default"``, ``"numpy-legacy"``, ``"off"``) and ``steps`` override the
    scenario as the command line's flags do. With ``measure_time`` off (the
    default) the run carries no timing and the same inputs give the same
    bytes. The GIL is released while the simulation runs.
    """
    resolved = (scenario or Scenario()).copy()
    if isinstance(controller, str):
        resolved.set("controller.kind", controller)
    elif not callable(controller):
        raise TypeError("controller must be 'cec', 'p', 'gpi' or a function "
                        "f(state, reference, k) -> (v, w)")
    if noise is not None:
        resolved.set("noise.stream", noise)
    if seed is not None:
        if not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"seed: expected an integer >= 0, found {seed!r}")
        resolved.set("noise.seed", int(seed))
    if steps is not None:
        if not isinstance(steps, (int, np.integer)) or not 1 <= steps <= 1_000_000:
            raise ValueError(f"steps: expected 1 to 1000000, found {steps!r}")
        resolved._scenario.set_steps(int(steps))
    if isinstance(controller, str):
        return Run(_safetrack.simulate_builtin(resolved._scenario, measure_time))
    return Run(_safetrack.simulate_callable(resolved._scenario, controller,
                                            measure_time))


from . import snapshot  # noqa: E402  (uses _toml_value above)
