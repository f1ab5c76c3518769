"""The Python module against the command line and the course starter.

Run by ctest (python_module_test) with PYTHONPATH=build/python and
SAFETRACK set to the binary; by hand:
    PYTHONPATH=build/python SAFETRACK=build/safetrack \
        /usr/bin/python3 -m pytest tests/python
"""
import os
import subprocess
import sys

import numpy as np
import pytest

import safetrack

sys.path.insert(0, os.path.dirname(__file__))
import gil_probe  # noqa: E402
import starter  # noqa: E402  (the course's own loop, kept as it was)

SAFETRACK = os.environ.get("SAFETRACK", "build/safetrack")


def python_p_controller(state, reference, k):
    """The starter's P law, written as a user would."""
    dx, dy = state[0] - reference[0], state[1] - reference[1]
    v = 0.55 * np.sqrt(dx * dx + dy * dy)
    w = 1.0 * ((reference[2] - state[2] + np.pi) % (2 * np.pi) - np.pi)
    return v, w


def test_default_scenario_is_the_cli_s(tmp_path):
    subprocess.run([SAFETRACK, "run", "--steps", "3", "--no-gif", "--no-report",
                    "--no-timing", "--out", str(tmp_path / "cli"), "-q"],
                   check=True)
    scenario = safetrack.Scenario()
    scenario._scenario.set_steps(3)
    assert scenario.to_toml() == (tmp_path / "cli" / "scenario.toml").read_text()
    assert scenario.steps == 3 and scenario.dt == 0.5 and scenario.name == "pr3"


@pytest.mark.parametrize("controller", ["p", "cec", "gpi"])
def test_a_saved_run_is_the_cli_s_folder(tmp_path, controller):
    args = ["--controller", controller, "--seed", "4", "--steps", "30"]
    overrides = {}
    if controller == "gpi":
        # A small grid, solved in a moment (the CLI caches it under out/gpi).
        overrides = {"gpi.error_points": [9, 9], "gpi.heading_points": 8,
                     "gpi.lookahead_v_points": 5, "gpi.lookahead_w_points": 5}
        for key, value in overrides.items():
            text = safetrack._toml_value(value)
            args += ["--set", f"{key}={text}"]
    subprocess.run([SAFETRACK, "run", *args, "--no-gif", "--no-report",
                    "--no-timing", "--out", str(tmp_path / "cli"), "-q"],
                   check=True, cwd=tmp_path)
    here = tmp_path / "here"
    here.mkdir()
    cwd = os.getcwd()
    os.chdir(here)
    try:
        run = safetrack.simulate(safetrack.Scenario(overrides=overrides),
                                 controller, seed=4, steps=30)
    finally:
        os.chdir(cwd)
    # Unlike the CLI, the module keeps its GPI solution in memory.
    assert os.listdir(here) == []
    written = run.save(tmp_path / "py")
    assert sorted(written) == sorted(
        f for f in os.listdir(tmp_path / "cli") if f != "run.json")
    for name in written:
        assert (tmp_path / "py" / name).read_bytes() == \
            (tmp_path / "cli" / name).read_bytes(), name
    assert run.states.shape == (31, 3)
    assert run.references.shape == (31, 3)
    assert run.controls.shape == (30, 2)
    assert run.times[-1] == 15.0
    assert run.metrics["controller"] == controller
    assert run.metrics["seed"] == 4


def test_a_python_controller_repeats_the_built_in_p_bit_for_bit():
    builtin = safetrack.simulate(controller="p", seed=10, noise="numpy-legacy")
    own = safetrack.simulate(controller=python_p_controller, seed=10,
                             noise="numpy-legacy")
    assert np.array_equal(builtin.states, own.states)
    assert np.array_equal(builtin.controls, own.controls)
    assert own.metrics["controller"] == "python"
    assert own.metrics["position_error_mean"] == \
        builtin.metrics["position_error_mean"]


def test_the_numpy_legacy_stream_repeats_the_starter_s_run():
    states, error = starter.run(10)
    run = safetrack.simulate(controller="p", seed=10, noise="numpy-legacy")
    assert run.states.shape == states.shape
    np.testing.assert_allclose(run.states, states, rtol=0, atol=1e-12)


def test_controls_are_clipped_as_the_simulator_clips_them():
    run = safetrack.simulate(controller=lambda s, r, k: (5.0, -3.0), steps=4,
                             noise="off")
    assert np.array_equal(run.requested, np.tile([5.0, -3.0], (4, 1)))
    assert np.array_equal(run.controls, np.tile([1.0, -1.0], (4, 1)))


def test_errors_carry_the_command_line_s_messages(tmp_path):
    with pytest.raises(ValueError, match=r"cec\.horizn: unknown key \(did you "
                                         r"mean 'cec\.horizon'\?\)"):
        safetrack.Scenario(overrides={"cec.horizn": 3})
    with pytest.raises(ValueError, match=r"cec\.horizon: expected an integer "
                                         r"from 1 to 500"):
        safetrack.Scenario(overrides={"cec.horizon": 0})
    with pytest.raises(FileNotFoundError):
        safetrack.Scenario(tmp_path / "nowhere.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[time]\ndt = \"fast\"\n")
    with pytest.raises(ValueError, match="bad.toml:2"):
        safetrack.Scenario(bad)
    with pytest.raises(ValueError, match="seed"):
        safetrack.simulate(controller="p", seed=-1)
    with pytest.raises(ValueError, match="controller.kind"):
        safetrack.simulate(controller="lqr")
    with pytest.raises(TypeError, match="two numbers"):
        safetrack.simulate(controller=lambda s, r, k: "fast", steps=3)


def test_an_exception_in_a_controller_propagates_and_stops_it(tmp_path):
    calls = []

    def failing(state, reference, k):
        calls.append(k)
        if k == 3:
            raise RuntimeError("boom at step 3")
        return 0.1, 0.0

    with pytest.raises(RuntimeError, match="boom at step 3"):
        safetrack.simulate(controller=failing, steps=50)
    assert calls == [0, 1, 2, 3]  # never called again after it raised


def test_the_gil_is_released_while_a_run_simulates():
    # A long CEC run (T = 60, 600 steps); a Python thread counts meanwhile.
    scenario = safetrack.Scenario(overrides={"cec.horizon": 60})
    elapsed, ticks = gil_probe.ticks_during(
        lambda: safetrack.simulate(scenario, "cec", steps=600))
    assert elapsed > 0.2 and ticks > 10, (elapsed, ticks)


def test_a_run_renders_as_the_command_line_renders_its_folder(tmp_path):
    run = safetrack.simulate(controller="cec", seed=4, steps=40)
    run.save(tmp_path / "run")
    assert run.render(tmp_path / "py.gif", size="200x200") == \
        [str(tmp_path / "py.gif")]
    run.render(tmp_path / "py.png", step=20, size="200x200")
    csv = str(tmp_path / "run" / "trajectory.csv")
    subprocess.run([SAFETRACK, "render", csv, "--size", "200x200", "--out",
                    str(tmp_path / "cli.gif"), "-q"], check=True)
    subprocess.run([SAFETRACK, "render", csv, "--size", "200x200", "--step",
                    "20", "--out", str(tmp_path / "cli.png"), "-q"], check=True)
    assert (tmp_path / "py.gif").read_bytes() == (tmp_path / "cli.gif").read_bytes()
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    with pytest.raises(ValueError, match="size: expected WxH"):
        run.render(tmp_path / "x.gif", size="1x1")
    with pytest.raises(ValueError, match="step"):
        run.render(tmp_path / "x.png", step=99)
    assert not (tmp_path / "x.gif").exists() and not (tmp_path / "x.png").exists()
    # The 3D view, as `safetrack render --view 3d` draws it.
    run.render(tmp_path / "py3d.png", step=20, size="320x240", view="3d")
    subprocess.run([SAFETRACK, "render", csv, "--view", "3d", "--size",
                    "320x240", "--step", "20", "--out",
                    str(tmp_path / "cli3d.png"), "-q"], check=True)
    assert (tmp_path / "py3d.png").read_bytes() == \
        (tmp_path / "cli3d.png").read_bytes()
    with pytest.raises(ValueError, match="render.fps: expected at most 100"):
        run.render(tmp_path / "x.gif", fps=200)
    with pytest.raises(ValueError, match="render.view"):
        run.render(tmp_path / "x.gif", view="side")


def test_snapshots_of_runs_from_python(tmp_path):
    from safetrack import snapshot
    golden = tmp_path / "golden"
    run = safetrack.simulate(controller="p", seed=2, steps=20)
    assert sorted(snapshot.update(golden, run)) == ["metrics.json",
                                                     "trajectory.csv"]
    same = snapshot.check(golden, run)
    assert same and same.status == "match"
    assert "result: all 2 files match" in str(same)
    other = safetrack.simulate(controller="p", seed=3, steps=20)
    differ = snapshot.check(golden, other)
    assert not differ and differ.status == "differ"
    assert "DIFFERS" in str(differ) and "starter_error" in str(differ)
    assert differ.diff_folder == str(golden) + ".snapshot-diff"
    assert os.path.isdir(differ.diff_folder)
    # Tolerances as --set gives them; a folder saved from Python works too.
    loose = snapshot.check(golden, other, set={"trajectory.abs": 10.0,
                                               "metrics.abs": 1e9},
                           write_diffs=False)
    assert loose, str(loose)
    other.save(tmp_path / "other")
    assert not snapshot.check(golden, tmp_path / "other", write_diffs=False)
    with pytest.raises(ValueError, match="nowhere"):
        snapshot.check(tmp_path / "nowhere", run)


def test_overrides_are_read_together(tmp_path):
    ref = tmp_path / "ref.csv"
    ref.write_text("x,y,theta\n0,0,0\n1,0.5,0.25\n")
    # reference.path before reference.kind, as --set takes them.
    scenario = safetrack.Scenario(overrides={"reference.path": str(ref),
                                             "reference.kind": "csv"})
    run = safetrack.simulate(scenario, controller="p", steps=3)
    assert run.references[1, 0] == 1.0  # the second waypoint's x
    with pytest.raises(ValueError, match="needs reference.path"):
        safetrack.Scenario(overrides={"reference.kind": "csv"})


def test_snapshots_of_foreign_csvs_by_column_name(tmp_path):
    from safetrack import snapshot
    golden = tmp_path / "golden.csv"
    golden.write_text("x,y,speed\n0,0,1\n1,2,1\n")
    log = tmp_path / "log.csv"
    log.write_text("yaw,y,x\n5,0,0\n6,2,1\n")
    refused = snapshot.check(golden, log)
    assert refused.status == "error"
    assert "it has no column 'speed' (--allow-extra-columns" in str(refused)
    result = snapshot.check(golden, log, allow_extra_columns=True)
    assert result, str(result)
    assert "only in golden: speed; only in new: yaw" in str(result)
    # The review page, as --html writes it.
    moved = tmp_path / "moved.csv"
    moved.write_text("yaw,y,x\n5,0,0\n6,2.5,1\n")
    differ = snapshot.check(golden, moved, allow_extra_columns=True,
                            html=tmp_path / "review", write_diffs=False)
    assert differ.status == "differ"
    assert differ.page == str(tmp_path / "review" / "index.html")
    page = open(differ.page, encoding="utf-8").read()
    assert "DIFFERS" in page and "<th>largest |Δ|</th>" in page
