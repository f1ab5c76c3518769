"""A pytest plugin for trajectory snapshots, as pytest-mpl and syrupy work.

Load it from a ``conftest.py`` (``pytest_plugins = ["safetrack.pytest_plugin"]``)
or with ``pytest -p safetrack.pytest_plugin``; then in a test:

    def test_course(trajectory_snapshot):
        run = safetrack.simulate(controller="cec", seed=4, steps=40)
        trajectory_snapshot.assert_match(run, "cec_seed4")

Goldens live beside the test file, in ``__snapshots__/<test file>/<name>/``
(a folder as ``safetrack snapshot update`` makes it, with its optional
``snapshot.toml`` of tolerances). ``pytest --safetrack-update`` writes them
from the runs the tests make. A mismatch fails the test with the command
line's report and leaves the diff figures in the test's temporary folder
(``--safetrack-diff-dir DIR`` puts them under DIR instead).
"""
from __future__ import annotations

import os
import re
from typing import Any, Mapping, Optional

import pytest

from . import snapshot

__all__ = ["TrajectorySnapshot"]


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("safetrack")
    group.addoption("--safetrack-update", action="store_true", default=False,
                    help="write the trajectory snapshots' goldens from the "
                         "runs the tests make instead of checking them")
    group.addoption("--safetrack-diff-dir", default=None, metavar="DIR",
                    help="where a failing snapshot leaves its diff figures "
                         "(default: the test's temporary folder)")


def pytest_report_header(config: pytest.Config) -> Optional[str]:
    if config.getoption("--safetrack-update"):
        return "safetrack: updating trajectory snapshots"
    return None


class TrajectorySnapshot:
    """The ``trajectory_snapshot`` fixture: checks runs against goldens."""

    def __init__(self, test_path: str, update: bool, diff_root: str) -> None:
        stem = os.path.splitext(os.path.basename(test_path))[0]
        self.folder = os.path.join(os.path.dirname(test_path), "__snapshots__",
                                   stem)
        self.update = update
        self.diff_root = diff_root
        self.updated: list = []

    def golden(self, name: str) -> str:
        """The golden folder of ``name``."""
        if not re.fullmatch(r"[A-Za-z0-9._-]+", name) or name in (".", ".."):
            raise ValueError(f"snapshot name {name!r}: expected letters, "
                             "digits, '.', '_' or '-'")
        return os.path.join(self.folder, name)

    def assert_match(self, run: Any, name: str,
                     **tolerances: Any) -> None:
        """Checks ``run`` (a Run or a run folder) against the golden
        ``name``; with ``--safetrack-update`` writes the golden instead.
        ``tolerances`` are snapshot.toml keys with the dot as ``__``
        (``trajectory__abs=1e-9``) or a mapping in ``set=``."""
        golden = self.golden(name)
        if self.update:
            os.makedirs(golden, exist_ok=True)
            snapshot.update(golden, run)
            self.updated.append(golden)
            return
        if not os.path.isdir(golden):
            pytest.fail(f"no golden for snapshot {name!r} at {golden}: run "
                        "pytest --safetrack-update to write it", pytrace=False)
        assignments: Mapping[str, Any] = dict(tolerances.pop("set", {}) or {})
        assignments.update({k.replace("__", "."): v
                            for k, v in tolerances.items()})
        diff_dir = os.path.join(self.diff_root, name)
        result = snapshot.check(golden, run, set=assignments,
                                diff_dir=diff_dir)
        if not result:
            where = (f"\ndiff figures: {result.diff_folder}"
                     if result.diff_folder and os.path.isdir(result.diff_folder)
                     else "")
            pytest.fail(f"snapshot {name!r} does not match {golden}:\n"
                        f"{result}{where}\n(pytest --safetrack-update "
                        "accepts the new run)", pytrace=False)


@pytest.fixture
def trajectory_snapshot(request: pytest.FixtureRequest,
                        tmp_path_factory: pytest.TempPathFactory
                        ) -> TrajectorySnapshot:
    """Checks runs against goldens beside the test (see the module)."""
    config = request.config
    root = config.getoption("--safetrack-diff-dir")
    if root is None:
        root = str(tmp_path_factory.mktemp("snapshot-diff"))
    else:
        root = os.path.join(root, request.node.name)
    return TrajectorySnapshot(str(request.node.fspath),
                              config.getoption("--safetrack-update"), root)
