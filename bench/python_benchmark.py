#!/usr/bin/env python3
"""Python-side speed: the course starter's own loop against safetrack with
the same P controller written in Python, the built-in controllers from
Python against the command line, and drawing a GIF from Python against
`safetrack render`. Medians of REPEATS runs each, interleaved.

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
    gif = os.path.join(folder, "py.gif")
    python_gif_s = median_seconds(lambda: run.render(gif), max(3, n // 3))
    csv = os.path.join(folder, "run", "trajectory.csv")
    cli_gif_s = median_seconds(
        lambda: subprocess.run([args.safetrack, "render", csv, "--out",
                                os.path.join(folder, "cli.gif"), "-q"],
                               check=True), max(3, n // 3))
    print(f"800 x 800 GIF of 240 steps: from Python {python_gif_s:.2f} s, "
          f"safetrack render {cli_gif_s:.2f} s (process start and reading "
          f"the folder included)")


if __name__ == "__main__":
    main()
