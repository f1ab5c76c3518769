"""Sweeps from Python: one scenario over many settings and noise seeds, in
parallel, as ``safetrack sweep`` runs them.

    result = safetrack.sweep(out="out/horizons", seeds=20,
                             cases={"T=5": {"cec.horizon": 5},
                                    "T=10": {"cec.horizon": 10}})
    result.records["position_error_mean"]   # one value per run (NumPy)
    print(result.summary)                   # the command line's tables

A sweep file works too: ``safetrack.sweep("assets/sweeps/controllers.toml",
out=...)``. The folder holds what the command line writes there (plan.json,
records.log, runs.csv, summary.md, figures/), and a sweep run again into it
resumes; GPI policies are solved in memory, never cached elsewhere.
"""
from __future__ import annotations

import json
import os
import tempfile
from typing import TYPE_CHECKING, Any, Dict, Mapping, Optional, Sequence, Union

import numpy as np

from . import _safetrack

if TYPE_CHECKING:
    from . import Scenario

__all__ = ["SweepResult", "sweep"]

PathLike = Union[str, os.PathLike]


class SweepResult:
    """A finished sweep: its records as columns, summary and figures."""

    def __init__(self, folder: str, columns: Dict[str, Any], summary: str,
                 figures: Sequence[str], executed: int, recorded: int) -> None:
        self.folder = folder
        #: ``case`` (names), a column per grid axis (and per ``columns``
        #: key; floats when every value is a number, else their text, as
        #: runs.csv has them), ``seed`` and every metrics.json number, one
        #: entry per run in run order (case-major).
        self.records = {k: (np.asarray(v) if not isinstance(v, list) else v)
                        for k, v in columns.items()}
        self.summary = summary
        self.figures = list(figures)
        self.executed = executed  # runs made by this call
        self.recorded = recorded  # runs found already recorded (a resume)

    def by_case(self, metric: str) -> Dict[str, np.ndarray]:
        """``metric``'s values per case, over its seeds."""
        values = self.records[metric]
        out: Dict[str, list] = {}
        for name, value in zip(self.records["case"], values):
            out.setdefault(name, []).append(value)
        return {name: np.asarray(v) for name, v in out.items()}

    def __repr__(self) -> str:
        return (f"SweepResult({self.folder!r}, runs={len(self.records['seed'])})")


def _quoted(text: str) -> str:
    return json.dumps(text)  # a TOML basic string


def _assignments(overrides: Mapping[str, Any]) -> str:
    from . import _toml_value
    return "[" + ", ".join(_quoted(f"{k}={_toml_value(v)}")
                           for k, v in overrides.items()) + "]"


def _sweep_text(name: str, scenario_file: Optional[str],
                overrides: Optional[Mapping[str, Any]],
                cases: Optional[Mapping[str, Mapping[str, Any]]],
                grid: Optional[Mapping[str, Sequence[Any]]],
                seeds: Any, metrics: Optional[Sequence[str]]) -> str:
    from . import _toml_value
    lines = [f"name = {_quoted(name)}"]
    if scenario_file is not None:
        lines.append(f"scenario = {_quoted(scenario_file)}")
    if overrides:
        lines.append(f"set = {_assignments(overrides)}")
    if isinstance(seeds, (int, np.integer)):
        lines.append(f"seeds = {int(seeds)}")
    else:
        lines.append(f"seeds = [{', '.join(str(int(s)) for s in seeds)}]")
    if metrics is not None:
        lines.append("metrics = [" + ", ".join(_quoted(m) for m in metrics) + "]")
    for case_name, case_overrides in (cases or {"base": {}}).items():
        lines += ["", "[[case]]", f"name = {_quoted(str(case_name))}",
                  f"set = {_assignments(case_overrides)}"]
    for key, values in (grid or {}).items():
        lines += ["", "[[grid]]", f"key = {_quoted(key)}",
                  "values = [" + ", ".join(_toml_value(v) for v in values) + "]"]
    return "\n".join(lines) + "\n"


def sweep(file: Optional[PathLike] = None, *, out: PathLike,
          scenario: Optional["Scenario"] = None,
          set: Optional[Mapping[str, Any]] = None,
          cases: Optional[Mapping[str, Mapping[str, Any]]] = None,
          grid: Optional[Mapping[str, Sequence[Any]]] = None,
          seeds: Any = None, metrics: Optional[Sequence[str]] = None,
          name: str = "python", jobs: int = 0, measure_time: bool = False,
          timing_jobs: int = 0, figures: bool = True,
          figure_metrics: Union[None, str, Sequence[str]] = None,
          figure_style: Any = None) -> SweepResult:
    """Runs a sweep into the folder ``out`` and returns its records.

    Either a sweep ``file`` (TOML, as ``safetrack sweep`` reads it; ``seeds``
    given as a count N or a ``range(first, last + 1)`` replaces its seeds as
    ``--seeds N`` and ``--seeds FIRST-LAST`` do) or the sweep
    in arguments: the base ``scenario`` (default: the embedded one), ``set``
    overrides for every case, ``cases`` by name (each a mapping of
    ``section.key`` overrides), ``grid`` axes (``{"cec.gamma": [0.8, 0.9]}``,
    every case at every point), ``seeds`` (a count: 1..N, or a list;
    default 10) and the
    summarized ``metrics``. Validated as sweep files are, with their
    messages. ``jobs`` worker threads (0: every core); the records do not
    depend on it. Timing is off unless ``measure_time``; then at most
    ``timing_jobs`` runs measure at once (1: clean per-step times; 0: as
    many as ``jobs``). More seeds into a folder of the same sweep run only
    the new ones. The GIL is released while it runs; Ctrl-C stops it, and
    running it again resumes.

    ``figure_metrics`` (a metric, a list of them, or ``"all"``) and
    ``figure_style`` (``"column"``, ``"page"``, ``"screen"`` or a mapping of
    the ``[figures]`` style keys, as ``safetrack.figures`` takes it) choose
    the figures as ``--figure-metric`` and ``--figure-style`` do, over the
    file's ``[figures]`` table.
    """
    from . import _figure_style
    if isinstance(figure_metrics, str):
        figure_metrics = [figure_metrics]
    metrics_asked = [str(m) for m in (figure_metrics or [])]
    style_asked = _figure_style(figure_style, "figure_style")
    for label, value in (("jobs", jobs), ("timing_jobs", timing_jobs)):
        if not isinstance(value, (int, np.integer)) or value < 0:
            raise ValueError(f"{label}: expected an integer >= 0, "
                             f"found {value!r}")
    out = os.fspath(out)
    if file is not None:
        if any(v is not None for v in (scenario, set, cases, grid, metrics)):
            raise ValueError("give a sweep file or the sweep's arguments, "
                             "not both")
        path = os.fspath(file)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"{path}: no such sweep file")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        first_seed, seed_count = 1, 0
        if isinstance(seeds, range) and seeds.step == 1 and len(seeds) >= 1 \
                and seeds.start >= 1:
            first_seed, seed_count = seeds.start, len(seeds)
        elif isinstance(seeds, (int, np.integer)) and seeds >= 1:
            seed_count = int(seeds)
        elif seeds is not None:
            raise ValueError(f"seeds: with a sweep file, a count >= 1 "
                             f"(--seeds N) or a range(first, last + 1) "
                             f"from 1 (--seeds FIRST-LAST), found {seeds!r}")
        result = _safetrack.sweep(text, path, os.path.dirname(path) or ".",
                                  out, int(jobs), int(timing_jobs),
                                  seed_count, first_seed,
                                  bool(measure_time), bool(figures),
                                  metrics_asked, style_asked)
        return SweepResult(out, *result)
    with tempfile.TemporaryDirectory(prefix="safetrack-sweep-") as temporary:
        scenario_file = None
        if scenario is not None:
            scenario_file = os.path.join(temporary, "scenario.toml")
            with open(scenario_file, "w", encoding="utf-8") as f:
                f.write(scenario.to_toml())
        text = _sweep_text(name, scenario_file, set, cases, grid,
                           10 if seeds is None else seeds, metrics)
        result = _safetrack.sweep(text, "sweep(...)", temporary, out,
                                  int(jobs), int(timing_jobs), 0, 1,
                                  bool(measure_time), bool(figures),
                                  metrics_asked, style_asked)
    return SweepResult(out, *result)
