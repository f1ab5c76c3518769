"""The course starter's experiment in safetrack: its P controller and its
noise stream (seed 10) for 240 steps, then the same with the CEC; prints
the starter's error and writes both GIFs.

    PYTHONPATH=build/python python3 python/examples/starter_experiment.py [OUT]
"""
import sys

import safetrack

out = sys.argv[1] if len(sys.argv) > 1 else "out/examples"
scenario = safetrack.Scenario()
for controller in ("p", "cec"):
    run = safetrack.simulate(scenario, controller, seed=10, noise="numpy-legacy")
    m = run.metrics
    print(f"{controller:>3}: final error {m['starter_error']:.3f} "
          f"({m['starter_error_wrapped']:.3f} with headings wrapped), "
          f"mean position error {m['position_error_mean']:.3f} m, "
          f"{m['collisions']} collisions")
    run.save(f"{out}/{controller}")
    run.render(f"{out}/{controller}/animation.gif", size="400x400")
