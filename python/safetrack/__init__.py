"""safetrack from Python: scenarios, closed-loop runs and their arrays.

    import safetrack
    scenario = safetrack.Scenario(overrides={"cec.horizon": 20})
    run = safetrack.simulate(scenario, controller="cec", seed=3)
    run.states          # (N + 1, 3) NumPy array of x, y, theta
    run.metrics         # the keys of metrics.json
    run.save("out/py")  # trajectory.csv, metrics.json, scenario.toml, plan.csv

Runs also come from elsewhere: ``Run.load(folder)`` reads a run folder and
``Run.from_arrays(states, ...)`` takes a trajectory as NumPy arrays, to be
drawn (``render``), measured and snapshot-checked as safetrack's own.
``Env`` steps a closed loop one control at a time (Gymnasium's interface);
``solve_gpi`` returns a GPI ``Policy``.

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

__all__ = ["Scenario", "Run", "simulate", "render", "figures", "report",
           "sweep", "Env", "Policy", "solve_gpi", "snapshot"]

ControllerFunction = Callable[[np.ndarray, np.ndarray, int], Tuple[float, float]]
PathLike = Union[str, os.PathLike]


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
        if overrides:
            # Together, as --set reads them: in any order.
            self._scenario.apply([f"{key}={_toml_value(value)}"
                                  for key, value in overrides.items()])

    def set(self, key: str, value: Any) -> "Scenario":
        """Sets ``section.key`` (validated as ``--set`` is); returns self."""
        self._scenario.apply([f"{key}={_toml_value(value)}"])
        return self

    @classmethod
    def _wrap(cls, native: Any) -> "Scenario":
        """A Scenario around the compiled module's scenario object."""
        scenario = cls.__new__(cls)
        scenario._scenario = native
        return scenario

    def copy(self) -> "Scenario":
        return Scenario._wrap(self._scenario.copy())

    @property
    def name(self) -> str:
        return self._scenario.name

    @property
    def steps(self) -> int:
        """Steps k with k dt < duration."""
        return self._scenario.steps

    @property
    def dt(self) -> float:
        """The step, seconds."""
        return self._scenario.dt

    @property
    def seed(self) -> int:
        return self._scenario.seed

    @property
    def limits(self) -> Tuple[Tuple[float, float], Tuple[float, float]]:
        """((v_min, v_max), (w_min, w_max))."""
        return self._scenario.limits

    @property
    def arena(self) -> Tuple[Tuple[float, float], Tuple[float, float]]:
        """((x_min, x_max), (y_min, y_max)), metres."""
        return self._scenario.arena

    @property
    def start(self) -> np.ndarray:
        """The start pose (x, y, theta)."""
        return self._scenario.start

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
        return Scenario._wrap(self._run.scenario)

    def save(self, folder: Union[str, os.PathLike]) -> Sequence[str]:
        """Writes trajectory.csv, metrics.json, scenario.toml (and plan.csv
        when the controller plans) into ``folder``, byte for byte what
        ``safetrack run --no-gif --no-report`` writes; returns their names.
        """
        return self._run.save(os.fspath(folder))

    @property
    def plans(self) -> Sequence[np.ndarray]:
        """Per step with a control, the controller's predicted poses
        x_{k+1..k+T} as a (T, 3) array ((0, 3) for controllers without a
        plan)."""
        return self._run.plans

    @property
    def safety(self) -> np.ndarray:
        """(N,) bool: the steps whose control the safety filter changed."""
        return np.asarray(self._run.safety, dtype=bool)

    @classmethod
    def load(cls, folder: PathLike) -> "Run":
        """Reads a run folder (``safetrack run``'s or ``save``'s), checked as
        ``safetrack render`` checks it."""
        folder = os.fspath(folder)
        if not os.path.isdir(folder):
            raise FileNotFoundError(f"{folder}: no such run folder")
        return cls(_safetrack.load_run(folder))

    @classmethod
    def from_arrays(cls, states: Any, *, references: Any = None,
                    controls: Any = None, times: Any = None,
                    scenario: Optional[Scenario] = None) -> "Run":
        """A run safetrack did not simulate, to draw, measure and check.

        ``states`` is (N + 1, 3) of x, y, theta, or (N + 1, 2) of x, y with
        the heading taken from the direction of motion (held while the robot
        stands); ``references`` (N + 1, 3), ``controls`` (N, 2) (or N + 1 rows, the
        last ignored) and ``times``
        (N + 1,) seconds are optional. The world (arena, obstacles), control
        limits and cost the metrics use are ``scenario``'s; without one there
        is no world (no arena, obstacles or collisions) and the cost weights
        are safetrack's defaults. The metrics are those the arrays give:
        without references no errors (``None``), without controls no effort.
        """
        given = scenario is not None
        scenario = scenario or Scenario()
        states = _rows(states, "states", (2, 3))
        n = states.shape[0]
        if references is not None:
            references = _rows(references, "references", (3,), n)
        if controls is not None:
            controls = np.asarray(controls, dtype=np.float64)
            if controls.ndim == 2 and controls.shape[0] == n:
                controls = controls[:-1]  # the last row's control moves nothing
            controls = _rows(controls, "controls", (2,), n - 1)
        if times is not None:
            times = np.ascontiguousarray(times, dtype=np.float64)
            if times.shape != (n,):
                raise ValueError(f"times: expected shape ({n},), found "
                                 f"{times.shape}")
            if not np.all(np.isfinite(times)) or np.any(np.diff(times) <= 0):
                raise ValueError("times: expected finite, strictly increasing "
                                 "seconds")
        return cls(_safetrack.run_from_arrays(scenario._scenario, given,
                                              states, references, controls,
                                              times))

    def render(self, out: PathLike, *, step: Optional[int] = None,
               size: Optional[str] = None, fps: Optional[float] = None,
               stride: Optional[int] = None, view: Optional[str] = None,
               world: Optional[Scenario] = None,
               show: Optional[Mapping[str, bool]] = None) -> Sequence[str]:
        """Draws the run as ``safetrack render`` draws its folder.

        A GIF for a ``.gif`` path, else a folder of PNG frames, or with
        ``step`` the one frame of that step as PNG. ``size`` is ``"WxH"``;
        ``fps``, ``stride`` and ``view`` (``"top"`` or ``"3d"``) as the
        ``[render]`` keys, checked as they are; ``show`` maps ``grid``,
        ``reference_path``, ``trail``, ``plan``, ``hud`` to on or off;
        ``world`` a scenario whose arena, obstacles and [render] settings to
        draw instead of the run's. Returns the files written. The GIL is
        released while it draws.
        """
        settings = _render_settings(world or self.scenario, step, fps, stride,
                                    view, show)
        return self._render(settings, out, step, size, [], [])

    def _render(self, settings: Scenario, out: PathLike, step: Optional[int],
                size: Optional[str], compared: Sequence["Run"],
                labels: Sequence[str],
                layout: str = "overlay") -> Sequence[str]:
        return self._run.render(settings._scenario, os.fspath(out),
                                -1 if step is None else int(step), size or "",
                                [r._run for r in compared], list(labels),
                                layout)

    def __repr__(self) -> str:
        return f"Run(steps={len(self.controls)}, controller={self.metrics['controller']!r})"


def _rows(array: Any, name: str, columns: Tuple[int, ...],
          rows: Optional[int] = None) -> np.ndarray:
    """`array` as C-contiguous float64 rows of one of `columns` widths."""
    a = np.ascontiguousarray(array, dtype=np.float64)
    wanted = " or ".join(f"({'N' if rows is None else rows}, {c})"
                         for c in columns)
    if a.ndim != 2 or a.shape[1] not in columns or (rows is not None and a.shape[0] != rows):
        raise ValueError(f"{name}: expected shape {wanted}, found {a.shape}")
    if rows is None and a.shape[0] < 1:
        raise ValueError(f"{name}: expected at least one row")
    if name == "states" and not np.all(np.isfinite(a)):
        raise ValueError("states: expected finite numbers")
    return a


FigureStyle = Union[None, str, Mapping[str, Any]]


def _figure_style(style: FigureStyle, name: str) -> Any:
    """A figure style for the compiled module: None, a preset's name, or a
    dict of the sweep file's [figures] style keys with NumPy scalars made
    Python's (the module checks the keys and values)."""
    if style is None or isinstance(style, str):
        return style
    if not isinstance(style, Mapping):
        raise TypeError(f"{name}: expected None, a style (\"screen\", "
                        f"\"column\", \"page\") or a mapping of its keys, "
                        f"found {type(style).__name__}")
    return {str(key): value.item() if isinstance(value, np.generic) else value
            for key, value in style.items()}


def _labeled_runs(runs: Any, labels: Optional[Sequence[str]]
                  ) -> Tuple[Sequence[Run], Sequence[str]]:
    """A Run, a list of Runs or a dict of them by label, as runs and labels
    (by default their controllers')."""
    if isinstance(runs, Mapping):
        labels = list(runs.keys()) if labels is None else labels
        runs = list(runs.values())
    elif isinstance(runs, Run):
        runs = [runs]
    if not (isinstance(runs, (list, tuple)) and runs
            and all(isinstance(r, Run) for r in runs)):
        raise TypeError("expected a Run, a list of Runs or a dict of them")
    if labels is None:
        labels = [r.metrics["controller"] for r in runs]
    labels = [str(label) for label in labels]
    if len(labels) != len(runs):
        raise ValueError(f"labels: expected {len(runs)} names, found "
                         f"{len(labels)}")
    return list(runs), labels


def figures(runs: Any, out: PathLike, *,
            labels: Optional[Sequence[str]] = None,
            dpi: float = 150.0, style: FigureStyle = None) -> Sequence[str]:
    """Writes the figures ``safetrack report`` draws (trajectory, tracking
    error, controls, clearance, controller time when measured, GPI value
    and policy slices for GPI runs) as PNG, SVG and PDF into the folder
    ``out``: of one Run, or of runs compared (a list or a dict by label, as
    ``render`` takes them). ``style`` sizes them for a paper as
    ``--figure-style`` and its flags do: ``"column"`` (3.5 in, 8 pt, 300
    dpi), ``"page"`` (7 in, 9 pt) or ``"screen"``, or a mapping of the sweep
    file's ``[figures]`` keys (``{"style": "column", "width": "89mm",
    "font_size": 7, "dpi": 600, "text_as_text": True}``); ``dpi`` is the
    PNGs' resolution when the style sets none. Returns the files written."""
    runs, labels = _labeled_runs(runs, labels)
    return _safetrack.write_figures([r._run for r in runs], labels,
                                    os.fspath(out), float(dpi),
                                    _figure_style(style, "style"))


def report(runs: Any, out: PathLike, *,
           labels: Optional[Sequence[str]] = None,
           dpi: float = 150.0, style: FigureStyle = None) -> Sequence[str]:
    """Writes ``safetrack report``'s page (report.md, a self-contained
    report.html and figures/) of one Run or of runs compared into the folder
    ``out``, its figures in the ``style`` asked (as ``figures`` takes it).
    Returns the files written."""
    runs, labels = _labeled_runs(runs, labels)
    return _safetrack.write_report([r._run for r in runs], labels,
                                   os.fspath(out), float(dpi),
                                   _figure_style(style, "style"))


def _render_settings(scenario: Scenario, step: Optional[int],
                     fps: Optional[float], stride: Optional[int],
                     view: Optional[str],
                     show: Optional[Mapping[str, bool]]) -> Scenario:
    """``scenario`` with the render options set as [render] keys (checked
    as they are)."""
    settings = scenario.copy()
    if step is not None and (not isinstance(step, (int, np.integer)) or step < 0):
        raise ValueError(f"step: expected an integer >= 0, found {step!r}")
    if fps is not None:
        settings.set("render.fps", fps)
    if stride is not None:
        settings.set("render.stride", stride)
    if view is not None:
        settings.set("render.view", view)
    for key, value in (show or {}).items():
        settings.set(f"render.show_{key}", value)
    return settings


def render(runs: Any, out: PathLike, *, labels: Optional[Sequence[str]] = None,
           references: Any = None, controls: Any = None, times: Any = None,
           scenario: Optional[Scenario] = None, step: Optional[int] = None,
           size: Optional[str] = None, fps: Optional[float] = None,
           stride: Optional[int] = None, view: Optional[str] = None,
           world: Optional[Scenario] = None,
           show: Optional[Mapping[str, bool]] = None,
           layout: str = "overlay") -> Sequence[str]:
    """Draws one run or several in the same frames, as ``safetrack render``
    draws a run.

    ``runs`` is a Run, a NumPy array of states (with ``references``,
    ``controls``, ``times`` and ``scenario`` as in ``Run.from_arrays``), or
    a list of Runs or a dict of them by label (up to 7; the first is the
    main run: its reference, plan and heads-up values are drawn and the
    frames follow its times, then a longer run's to its end; each other
    run's trail and robot in its own colour at its last sample no later,
    each with a heads-up row of its own; ``labels`` names a list's runs, by
    default their controllers). ``layout`` is ``"overlay"`` (one view) or
    ``"grid"`` (a panel per run on the same axes), as ``--layout``. The
    other options are ``Run.render``'s; ``world`` defaults to the main
    run's scenario.
    """
    if not isinstance(runs, (Run, Mapping, list, tuple)) or (
            isinstance(runs, (list, tuple)) and runs
            and not isinstance(runs[0], Run)):
        runs = Run.from_arrays(runs, references=references, controls=controls,
                               times=times, scenario=scenario)
    runs, labels = _labeled_runs(runs, labels)
    main = runs[0]
    settings = _render_settings(world or main.scenario, step, fps, stride,
                                view, show)
    if len(runs) == 1:
        return main._render(settings, out, step, size, [], [])
    return main._render(settings, out, step, size, runs[1:], labels, layout)


def simulate(scenario: Optional[Scenario] = None,
             controller: Union[str, ControllerFunction] = "cec",
             *, seed: Optional[int] = None, noise: Optional[str] = None,
             steps: Optional[int] = None, measure_time: bool = False) -> Run:
    """Simulates one closed loop of ``scenario`` (default: the embedded one).

    ``controller`` is ``"cec"``, ``"p"`` or ``"gpi"`` (as ``--controller``),
    a ``Policy`` from ``solve_gpi`` (for this scenario), or a function
    ``f(state, reference, k) -> (v, w)``. ``"gpi"`` solves the scenario's
    policy once per session (or reads ``gpi.policy``'s file); unlike the
    command line it writes no cache file. ``seed``, ``noise``
    (``"default"``, ``"numpy-legacy"``, ``"off"``) and ``steps`` override the
    scenario as the command line's flags do. With ``measure_time`` off (the
    default) the run carries no timing and the same inputs give the same
    bytes. The GIL is released while the simulation runs.
    """
    if scenario is None and isinstance(controller, Policy):
        scenario = controller.scenario
    resolved = (scenario or Scenario()).copy()
    if isinstance(controller, str):
        resolved.set("controller.kind", controller)
    elif isinstance(controller, Policy):
        resolved.set("controller.kind", "gpi")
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
    if isinstance(controller, Policy):
        return Run(_safetrack.simulate_gpi(resolved._scenario,
                                           controller._policy, measure_time))
    if controller == "gpi":
        return Run(_safetrack.simulate_gpi(resolved._scenario, None,
                                           measure_time))
    if isinstance(controller, str):
        return Run(_safetrack.simulate_builtin(resolved._scenario, measure_time))
    return Run(_safetrack.simulate_callable(resolved._scenario, controller,
                                            measure_time))


from .gpi import Policy, solve_gpi  # noqa: E402  (they use Scenario above)
from .env import Env  # noqa: E402
from .sweep import SweepResult, sweep  # noqa: E402
from . import snapshot  # noqa: E402  (uses _toml_value above)
