#!/usr/bin/python3
"""A lower bound on the collisions that the noise alone causes from random
collision-free starts on the default scenario, whatever the controller.

A robot heading into a boundary (at an angle psi > pi/2 from its outward
normal) must first turn psi - pi/2 at |w| <= 1 rad/s before any forward
motion stops closing on it; standing still is the best it can do meanwhile,
and the noise walks its distance to the boundary as a Gaussian random walk
(sigma 0.04 m per step; exact for a wall, to first order for a circle). The
probability that the walk ends those n steps beyond the boundary,
P(S_n < -c), is a lower bound on its collision probability, and
P(S_n < -(c + 0.10)) one on a penetration deeper than 0.10 m. Prints the
expected collisions per 1,000 starts (uniform over the free space, uniform
heading, as bench/safety_benchmark draws them), those of starts more than
0.15 m from every boundary, and the expected runs deeper than 0.10 m per
1,000 with the chance that a set of 1,000 starts has at least one (1 -
exp(-expected), the runs being independent): what no controller can get
below. Needs python3-numpy.
"""
import math

import numpy as np

DT_S, SIGMA_M, W_MAX = 0.5, 0.04, 1.0
DEEP_M = 0.10  # the bound on the deepest penetration
OBSTACLES = [(-2.0, -2.0, 0.5), (1.0, 2.0, 0.5)]


def main():
    rng = np.random.default_rng(2)
    n = 2_000_000
    x, y = rng.uniform(-3, 3, n), rng.uniform(-3, 3, n)
    theta = rng.uniform(-math.pi, math.pi, n)
    boundaries = []  # (clearance, outward normal x, y)
    for cx, cy, r in OBSTACLES:
        d = np.hypot(x - cx, y - cy)
        boundaries.append((d - r, (x - cx) / d, (y - cy) / d))
    one, zero = np.ones(n), np.zeros(n)
    boundaries += [(x + 3, one, zero), (3 - x, -one, zero),
                   (y + 3, zero, one), (3 - y, zero, -one)]
    clearance = np.min([b[0] for b in boundaries], axis=0)
    free, far = clearance > 0, clearance > 0.15
    erf = np.vectorize(math.erf)
    floor = np.zeros(n)
    deep = np.zeros(n)
    for c, nx, ny in boundaries:
        into = -(np.cos(theta) * nx + np.sin(theta) * ny)
        turn = np.arcsin(np.clip(into, 0, 1))
        steps = np.ceil(turn / (W_MAX * DT_S) - 1e-12)
        z = -c / (SIGMA_M * np.sqrt(np.maximum(steps, 1)))
        p = np.where(steps > 0, 0.5 * (1 + erf(z / math.sqrt(2))), 0.0)
        floor = np.maximum(floor, p)
        z_deep = -(c + DEEP_M) / (SIGMA_M * np.sqrt(np.maximum(steps, 1)))
        p_deep = np.where(steps > 0, 0.5 * (1 + erf(z_deep / math.sqrt(2))),
                          0.0)
        deep = np.maximum(deep, p_deep)
    print("free starts drawn: %d" % free.sum())
    print("collisions per 1,000 starts at least: %.2f" %
          (1000 * floor[free].mean()))
    print("... of starts farther than 0.15 m from every boundary: %.3f" %
          (1000 * (floor * far)[free].mean()))
    expected_deep = 1000 * deep[free].mean()
    print("runs deeper than %.2f m per 1,000 starts at least: %.3f; a set of "
          "1,000 starts has one with probability at least %.2f" %
          (DEEP_M, expected_deep, 1 - math.exp(-expected_deep)))


if __name__ == "__main__":
    main()
