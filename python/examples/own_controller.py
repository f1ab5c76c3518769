"""A user's own controller against safetrack's CEC: a pursuit law written
in Python, run in safetrack's simulator with the same noise, alone and
under safetrack's safety filter; each measured and drawn, the three in one
animation, and the law stepped through the Gymnasium-style Env.

    PYTHONPATH=build/python python3 python/examples/own_controller.py [OUT]
"""
import sys

import numpy as np

import safetrack

out = sys.argv[1] if len(sys.argv) > 1 else "out/examples"


def pursuit(state, reference, k):
    """Drive towards the reference, turning towards it; faster when far."""
    dx, dy = reference[0] - state[0], reference[1] - state[1]
    bearing = np.arctan2(dy, dx) - state[2]
    bearing = (bearing + np.pi) % (2 * np.pi) - np.pi
    return 0.8 * np.hypot(dx, dy) * max(np.cos(bearing), 0.0), 1.5 * bearing


scenario = safetrack.Scenario()
filtered = scenario.copy().set("safety.mode", "on")
runs = {"pursuit": safetrack.simulate(scenario, pursuit, seed=4),
        "filtered": safetrack.simulate(filtered, pursuit, seed=4),
        "cec": safetrack.simulate(scenario, "cec", seed=4)}
for name, run in runs.items():
    m = run.metrics
    print(f"{name:>8}: mean position error {m['position_error_mean']:.3f} m, "
          f"min clearance {m['min_clearance']:.3f} m, "
          f"{m['collisions']} collisions, "
          f"{m['safety_interventions']} safety interventions")
    run.render(f"{out}/{name}.gif", size="400x400")
# All three in one animation, named in its legend.
safetrack.render(runs, f"{out}/compared.gif", size="600x600")

# The same law through the environment, one step at a time.
env = safetrack.Env(scenario, terminate_on_collision=True)
obs, info = env.reset(seed=4)
total = 0.0
while True:
    obs, reward, terminated, truncated, info = env.step(
        pursuit(obs[:3], obs[3:], info["step"]))
    total += reward
    if terminated or truncated:
        break
print(f"     env: {info['step']} steps, return {total:.1f}, "
      f"{'ended by a collision' if terminated else 'ran to the end'}")
