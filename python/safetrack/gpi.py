"""GPI policies from Python: solved in memory, saved, loaded, evaluated.

    policy = safetrack.solve_gpi(scenario)          # GIL released
    policy.value([0.1, -0.2, 0.3], phase=0)         # V at an error state
    run = safetrack.simulate(scenario, controller=policy)
    policy.save("pr3.policy"); safetrack.Policy.load("pr3.policy", scenario)

A policy belongs to the problem its scenario describes (grid, noise,
costs, obstacles); ``simulate`` refuses one solved for another scenario.
"""
from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any, Optional, Tuple, Union

import numpy as np

from . import _safetrack

if TYPE_CHECKING:
    from . import Scenario

__all__ = ["Policy", "solve_gpi"]


class Policy:
    """A solved GPI problem: values and greedy controls on its grid."""

    def __init__(self, policy: Any) -> None:
        self._policy = policy

    @classmethod
    def load(cls, path: Union[str, os.PathLike],
             scenario: Optional["Scenario"] = None) -> "Policy":
        """Reads a policy file (``safetrack gpi``'s or ``save``'s), checked
        against ``scenario``'s problem (default: the embedded scenario)."""
        from . import Scenario
        path = os.fspath(path)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"{path}: no such policy file")
        scenario = scenario or Scenario()
        return cls(_safetrack.load_policy(path, scenario._scenario))

    def save(self, path: Union[str, os.PathLike]) -> None:
        """Writes the policy file ``safetrack run --policy`` reads (complete
        or not at all)."""
        self._policy.save(os.fspath(path))

    @property
    def scenario(self) -> "Scenario":
        from . import Scenario
        return Scenario._wrap(self._policy.scenario)

    @property
    def shape(self) -> Tuple[int, int, int, int]:
        """(layers, x nodes, y nodes, heading nodes)."""
        return self._policy.shape

    @property
    def axes(self) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The grid's nodes: position errors x and y (m), heading error
        (rad)."""
        x, y, h = self._policy.axes
        return np.asarray(x), np.asarray(y), np.asarray(h)

    @property
    def values(self) -> np.ndarray:
        """V on the grid, shaped ``shape``."""
        return self._policy.values.reshape(self.shape)

    @property
    def controls(self) -> np.ndarray:
        """The greedy control (v, w) at every node, shaped ``shape + (2,)``."""
        return self._policy.controls.reshape(self.shape + (2,))

    def value(self, error: Any, phase: int = 0) -> float:
        """V at the error state ``(ex, ey, etheta)`` on layer ``phase`` (the
        step modulo the reference's period), interpolated linearly between
        nodes, held beyond the position grid, the heading wrapped."""
        e = np.asarray(error, dtype=np.float64)
        if e.shape != (3,):
            raise ValueError(f"error: expected shape (3,), found {e.shape}")
        layers = self.shape[0]
        if not isinstance(phase, (int, np.integer)) or not 0 <= phase < layers:
            raise ValueError(f"phase: expected an integer 0 to {layers - 1}, "
                             f"found {phase!r}")
        return self._policy.value(int(phase), float(e[0]), float(e[1]),
                                  float(e[2]))

    @property
    def iterations(self) -> int:
        return self._policy.iterations

    @property
    def converged(self) -> bool:
        return self._policy.converged

    @property
    def residual(self) -> float:
        return self._policy.residual

    @property
    def seconds(self) -> float:
        """The solve's wall time (0 for a policy read from a file)."""
        return self._policy.seconds

    def __str__(self) -> str:
        return self._policy.summary()

    def __repr__(self) -> str:
        return (f"Policy(shape={self.shape}, iterations={self.iterations}, "
                f"converged={self.converged})")


def solve_gpi(scenario: Optional["Scenario"] = None, *,
              threads: int = 0) -> Policy:
    """Solves the GPI problem ``scenario``'s [gpi] keys describe (as
    ``safetrack gpi``, without writing a file). ``threads`` 0 uses every
    core; the result is the same for any count. The GIL is released."""
    from . import Scenario
    if not isinstance(threads, (int, np.integer)) or threads < 0:
        raise ValueError(f"threads: expected an integer >= 0, found {threads!r}")
    scenario = scenario or Scenario()
    return Policy(_safetrack.solve_gpi(scenario._scenario, int(threads)))
