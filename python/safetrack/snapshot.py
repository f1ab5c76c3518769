"""Snapshot checks from Python, as ``safetrack snapshot`` makes them.

    from safetrack import snapshot
    result = snapshot.check("tests/golden/run", run)   # a folder or a Run
    assert result, str(result)                          # str(): the report
    snapshot.update("tests/golden/run", run)           # make the golden

Tolerances come from ``GOLDEN/snapshot.toml``, then ``set`` (its keys, as
``--set`` takes them: ``{"trajectory.abs": 1e-6}``).
"""
from __future__ import annotations

import os
import shutil
import tempfile
from typing import Any, Mapping, Optional, Sequence, Union

from . import _safetrack

__all__ = ["Result", "check", "update"]

PathLike = Union[str, os.PathLike]


class Result:
    """A check's outcome: truthy when every compared file matches."""

    def __init__(self, status: str, report: str, diff_folder: str,
                 page: str = "") -> None:
        self.status = status            # "match", "differ" or "error"
        self.report = report            # the command line's report
        self.diff_folder = diff_folder  # where the diff figures went, or ""
        self.page = page                # the review page (html=), or ""

    def __bool__(self) -> bool:
        return self.status == "match"

    def __str__(self) -> str:
        return self.report

    def __repr__(self) -> str:
        return f"snapshot.Result({self.status!r})"


def _as_folder(run: Any, folder: str) -> str:
    """A run folder's path: the path given, or a Run saved into `folder`."""
    if hasattr(run, "save"):
        run.save(folder)
        return folder
    return os.fspath(run)


def check(golden: PathLike, run: Any, *, set: Optional[Mapping[str, Any]] = None,
          diff_dir: Optional[PathLike] = None, write_diffs: bool = True,
          verbose: bool = False, include_timing: bool = False,
          allow_extra_columns: bool = False,
          html: Optional[PathLike] = None) -> Result:
    """Compares ``run`` (a run folder, a file, or a Run) with ``golden``.

    Timing data (``solve_us`` columns, ``solve_us_*`` and ``wall_s``
    metrics, ``figures/solve_time.*``) and the run manifest are not
    compared unless ``include_timing`` (timing) or ``snapshot.toml`` says so.
    CSV columns are matched by name; with ``allow_extra_columns`` the
    columns only one file has are reported instead of refused.

    ``html`` names a folder for the review page (``html/index.html``, as
    ``--html`` writes it): every file's verdict, its largest differences
    and golden | new | diff images, failing files first; ``Result.page``
    is its path.

    A Run is saved to a temporary folder first; its diff figures go to
    ``diff_dir`` (default ``GOLDEN.snapshot-diff`` for a Run, the command
    line's ``RUN.snapshot-diff`` for a folder).
    """
    from . import _toml_value  # the package's TOML writer
    golden = os.fspath(golden)
    assignments = [f"{k}={_toml_value(v)}" for k, v in (set or {}).items()]
    if allow_extra_columns:
        assignments.append("trajectory.allow_extra_columns=true")
    temporary = None
    try:
        if hasattr(run, "save"):
            temporary = tempfile.mkdtemp(prefix="safetrack-snapshot-")
            fresh = _as_folder(run, os.path.join(temporary, "run"))
            if diff_dir is None:
                diff_dir = golden.rstrip("/") + ".snapshot-diff"
        else:
            fresh = os.fspath(run)
        status, report, folder, page = _safetrack.snapshot_check(
            golden, fresh, assignments, os.fspath(diff_dir or ""),
            write_diffs, verbose, include_timing,
            os.fspath(html) if html is not None else "")
        return Result(status, report, folder, page)
    finally:
        if temporary is not None:
            shutil.rmtree(temporary, ignore_errors=True)


def update(golden: PathLike, run: Any, *,
           include_timing: bool = False) -> Sequence[str]:
    """Makes ``golden`` hold ``run``'s compared files (timing data removed
    unless ``include_timing``; never the run manifest), keeping its other
    files (snapshot.toml); returns the names written."""
    temporary = None
    try:
        if hasattr(run, "save"):
            temporary = tempfile.mkdtemp(prefix="safetrack-snapshot-")
            fresh = _as_folder(run, os.path.join(temporary, "run"))
        else:
            fresh = os.fspath(run)
        return _safetrack.snapshot_update(os.fspath(golden), fresh,
                                          include_timing)
    finally:
        if temporary is not None:
            shutil.rmtree(temporary, ignore_errors=True)
