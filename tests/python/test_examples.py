"""The example scripts under python/examples run and say what they did."""
import os
import re
import subprocess
import sys

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "python",
                        "examples")


def run_example(name, out):
    result = subprocess.run([sys.executable, os.path.join(EXAMPLES, name),
                             str(out)], check=True, capture_output=True,
                            text=True)
    return result.stdout


def test_the_starter_experiment(tmp_path):
    text = run_example("starter_experiment.py", tmp_path)
    # The starter's own loop prints "Final error: 2180.503369563635".
    assert re.search(r"^  p: final error 2180\.503 ", text, re.M), text
    assert re.search(r"^cec: .* 0 collisions$", text, re.M), text
    for controller in ("p", "cec"):
        assert (tmp_path / controller / "trajectory.csv").is_file()
        assert (tmp_path / controller / "animation.gif").stat().st_size > 0


def test_a_user_s_controller_against_the_cec(tmp_path):
    text = run_example("own_controller.py", tmp_path)
    rows = dict(re.findall(r"^ *(\w+): mean position error ([\d.]+) m", text,
                           re.M))
    assert set(rows) == {"pursuit", "filtered", "cec"}, text
    assert float(rows["cec"]) < float(rows["pursuit"])
    collisions = dict(re.findall(r"^ *(\w+): .*, (\d+) collisions", text,
                                 re.M))
    assert int(collisions["filtered"]) < int(collisions["pursuit"])
    assert re.search(r"^ +env: \d+ steps, return -[\d.]+, ", text, re.M), text
    for name in ("pursuit", "filtered", "cec", "compared"):
        assert (tmp_path / f"{name}.gif").stat().st_size > 0
