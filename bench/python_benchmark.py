#!/usr/bin/env python3
"""Python-side speed: the course starter's own loop against safetrack with
the same P controller written in Python, the built-in controllers from
Python against the command line, drawing a GIF from NumPy arrays against
`safetrack render` and against matplotlib's FuncAnimation of the same scene
(when python3-matplotlib is installed: `apt install python3-matplotlib`;
a comparison only, never a dependency), and Env.step's rate. Medians of
REPEATS runs each.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_benchmark.py \
        [--safetrack build/safetrack] [--repeats 15]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import safetrack

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests",
                                "python"))
import starter  # noqa: E402


def python_p_controller(state, reference, k):
    dx, dy = state[0] - reference[0], state[1] - reference[1]
    v = 0.55 * np.sqrt(dx * dx + dy * dy)
    w = 1.0 * ((reference[2] - state[2] + np.pi) % (2 * np.pi) - np.pi)
    return v, w


def median_seconds(function, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--safetrack", default="build/safetrack")
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()
    n = args.repeats
    folder = tempfile.mkdtemp()

    starter_s = median_seconds(lambda: starter.run(10), n)
    callback_s = median_seconds(
        lambda: safetrack.simulate(controller=python_p_controller, seed=10,
                                   noise="numpy-legacy"), n)
    print(f"P controller in Python, 240 steps: the starter's loop "
          f"{starter_s * 1e3:.1f} ms, safetrack with the callback "
          f"{callback_s * 1e3:.1f} ms ({starter_s / callback_s:.1f}x faster)")

    cec = safetrack.simulate(controller="cec", measure_time=True)
    subprocess.run([args.safetrack, "run", "--no-gif", "--no-report", "-q",
                    "--out", os.path.join(folder, "cli")], check=True)
    with open(os.path.join(folder, "cli", "metrics.json")) as f:
        cli_metrics = json.load(f)
    print(f"CEC per step (median solve): from Python "
          f"{cec.metrics['solve_us_median']:.1f} us, the command line "
          f"{cli_metrics['solve_us_median']:.1f} us")

    run = safetrack.simulate(controller="cec", seed=4)
    run.save(os.path.join(folder, "run"))
    states, references = run.states, run.references
    controls = run.controls
    gif = os.path.join(folder, "py.gif")
    python_gif_s = median_seconds(
        lambda: safetrack.render(states, gif, references=references,
                                 controls=controls), max(3, n // 3))
    csv = os.path.join(folder, "run", "trajectory.csv")
    cli_gif_s = median_seconds(
        lambda: subprocess.run([args.safetrack, "render", csv, "--out",
                                os.path.join(folder, "cli.gif"), "-q"],
                               check=True), max(3, n // 3))
    print(f"800 x 800 GIF of 240 steps: from NumPy arrays {python_gif_s:.2f} s, "
          f"safetrack render {cli_gif_s:.2f} s (process start and reading "
          f"the folder included)")
    matplotlib_s = matplotlib_gif_seconds(states, references,
                                          os.path.join(folder, "mpl.gif"))
    if matplotlib_s is not None:
        print(f"  matplotlib FuncAnimation of the same scene, saved as GIF "
              f"(PillowWriter): {matplotlib_s:.2f} s "
              f"({matplotlib_s / python_gif_s:.0f}x slower)")

    env = safetrack.Env()
    pairs = [tuple(u) for u in controls]

    def episode():
        env.reset(seed=4)
        for u in pairs:
            env.step(u)

    env_s = median_seconds(episode, n)
    print(f"Env.step: {len(pairs) / env_s:,.0f} steps per second "
          f"({env_s / len(pairs) * 1e6:.1f} us a step, 240-step episodes)")


def matplotlib_gif_seconds(states, references, path):
    """The scene a matplotlib user draws (arena, obstacles, reference path,
    trail, robot and reference markers, a heads-up title) at 800 x 800 and
    15 fps, timed once; None without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.animation import FuncAnimation, PillowWriter
    except ImportError:
        print("  (matplotlib is not installed: its comparison is left out)")
        return None
    start = time.perf_counter()
    fig, ax = plt.subplots(figsize=(8, 8), dpi=100)
    ax.set_xlim(-3.2, 3.2)
    ax.set_ylim(-3.2, 3.2)
    ax.set_aspect("equal")
    ax.grid(True)
    ax.plot([-3, 3, 3, -3, -3], [-3, -3, 3, 3, -3], "k-")
    for cx, cy in ((-2.0, -2.0), (1.0, 2.0)):
        ax.add_patch(plt.Circle((cx, cy), 0.5, color="gray"))
    ax.plot(references[:, 0], references[:, 1], "-", color="tab:blue",
            alpha=0.4)
    trail, = ax.plot([], [], "-", color="tab:orange")
    robot = ax.quiver([0], [0], [1], [0], color="tab:red", scale=20)
    target = ax.quiver([0], [0], [1], [0], color="tab:blue", scale=20)
    title = ax.set_title("")

    def draw(k):
        trail.set_data(states[:k + 1, 0], states[:k + 1, 1])
        for arrow, pose in ((robot, states[k]), (target, references[k])):
            arrow.set_offsets([pose[:2]])
            arrow.set_UVC([np.cos(pose[2])], [np.sin(pose[2])])
        error = np.hypot(*(states[k, :2] - references[k, :2]))
        title.set_text(f"t = {0.5 * k:.1f} s  step {k}  error {error:.3f} m")
        return trail, robot, target, title

    animation = FuncAnimation(fig, draw, frames=len(states), blit=False)
    animation.save(path, writer=PillowWriter(fps=15))
    plt.close(fig)
    return time.perf_counter() - start

if __name__ == "__main__":
    main()
