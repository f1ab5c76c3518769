"""The stepping environment, GPI policies, and runs from folders and arrays.

Run by ctest (python_module_test) with the rest of tests/python.
"""
import os
import signal
import subprocess
import threading
import time
import sys
import tomllib

import numpy as np
import pytest

import safetrack

sys.path.insert(0, os.path.dirname(__file__))
import gil_probe  # noqa: E402

SAFETRACK = os.environ.get("SAFETRACK", "build/safetrack")

# A GPI grid solved in a moment.
SMALL_GPI = {"gpi.error_points": [9, 9], "gpi.heading_points": 8,
             "gpi.lookahead_v_points": 5, "gpi.lookahead_w_points": 5}


def cli(*args, cwd=None):
    subprocess.run([SAFETRACK, *map(str, args), "-q"], check=True, cwd=cwd)


def gamma_of(scenario):
    return tomllib.loads(scenario.to_toml())["cost"]["gamma"]


# --- Env ---------------------------------------------------------------------

def test_env_driven_with_a_run_s_controls_repeats_the_run():
    scenario = safetrack.Scenario()
    run = safetrack.simulate(scenario, "p", seed=10, noise="numpy-legacy")
    env = safetrack.Env(safetrack.Scenario(overrides={
        "noise.stream": "numpy-legacy"}))
    obs, info = env.reset(seed=10)
    assert np.array_equal(obs[:3], run.states[0])
    assert np.array_equal(obs[3:], run.references[0])
    assert info == {"step": 0, "seed": 10, "clearance": 1.5, "collision": False}
    rewards = []
    for k, control in enumerate(run.controls):
        obs, reward, terminated, truncated, info = env.step(control)
        rewards.append(reward)
        assert np.array_equal(obs[:3], run.states[k + 1])
        assert not terminated
        assert truncated == (k == len(run.controls) - 1)
    assert info["step"] == 240
    episode = env.run()
    assert np.array_equal(episode.states, run.states)
    # Rewards are minus the stage costs: their discounted sum is minus the
    # run's discounted cost.
    gamma = gamma_of(scenario)
    discounted = sum(gamma ** k * r for k, r in enumerate(rewards))
    assert discounted == pytest.approx(-run.metrics["discounted_cost"],
                                       rel=1e-12)
    with pytest.raises(RuntimeError, match="episode has ended"):
        env.step((0.0, 0.0))


def test_env_clips_terminates_on_collision_and_checks_actions():
    # Facing the right wall from 0.3 m: full speed reaches it in one step.
    env = safetrack.Env(safetrack.Scenario(overrides={"noise.stream": "off"}),
                        terminate_on_collision=True)
    with pytest.raises(RuntimeError, match="reset"):
        env.step((1.0, 0.0))
    obs, _ = env.reset(options={"start": (2.7, 0.0, 0.0)})
    assert obs[0] == 2.7
    obs, reward, terminated, truncated, info = env.step((5.0, 0.0))
    assert np.array_equal(info["control"], [1.0, 0.0])  # clipped
    assert obs[0] == pytest.approx(3.2)
    assert terminated and not truncated
    assert info["collision"] and info["clearance"] == pytest.approx(-0.2)
    assert reward < 0
    with pytest.raises(ValueError, match="action: expected two finite"):
        env.reset()
        env.step((1.0,))
    with pytest.raises(ValueError, match="start"):
        env.reset(options={"start": (1.0, 2.0)})
    # Without termination the episode goes on through the collision.
    free = safetrack.Env(safetrack.Scenario(overrides={"noise.stream": "off"}))
    free.reset(options={"start": (2.7, 0.0, 0.0)})
    _, _, terminated, _, info = free.step((1.0, 0.0))
    assert info["collision"] and not terminated
    # The safety filter, when the scenario turns it on, keeps it out.
    safe = safetrack.Env(safetrack.Scenario(overrides={
        "noise.stream": "off", "safety.mode": "on"}))
    safe.reset(options={"start": (2.7, 0.0, 0.0)})
    _, _, _, _, info = safe.step((1.0, 0.0))
    assert info["safety_intervened"] and not info["collision"]


def test_env_random_starts_are_free_and_repeat_with_the_seed():
    env = safetrack.Env(random_start=True)
    starts = [env.reset(seed=s)[0][:3] for s in (1, 2, 1)]
    assert np.array_equal(starts[0], starts[2])
    assert not np.array_equal(starts[0], starts[1])
    for seed in range(20):
        _, info = env.reset(seed=seed)
        assert info["clearance"] >= 0
    # Without a seed each episode takes the next one.
    env.reset(seed=7)
    assert env.reset()[1]["seed"] == 8
    assert env.action_space.contains(env.action_space.sample())
    assert env.action_space.shape == (2,) and env.observation_space.shape == (6,)


# --- GPI policies --------------------------------------------------------------

def test_a_policy_solved_in_python_is_the_cli_s_file(tmp_path):
    scenario = safetrack.Scenario(overrides=SMALL_GPI)
    policy = safetrack.solve_gpi(scenario, threads=1)
    assert policy.converged and policy.shape == (100, 9, 9, 8)
    policy.save(tmp_path / "py.policy")
    args = []
    for key, value in SMALL_GPI.items():
        args += ["--set", f"{key}={safetrack._toml_value(value)}"]
    cli("gpi", *args, "--out", tmp_path / "cli.policy")
    assert (tmp_path / "py.policy").read_bytes() == \
        (tmp_path / "cli.policy").read_bytes()
    # Thread counts give the same solution.
    assert np.array_equal(safetrack.solve_gpi(scenario, threads=2).values,
                          policy.values)
    loaded = safetrack.Policy.load(tmp_path / "cli.policy", scenario)
    assert np.array_equal(loaded.values, policy.values)
    assert np.array_equal(loaded.controls, policy.controls)
    with pytest.raises(ValueError, match="solved for another scenario"):
        safetrack.Policy.load(tmp_path / "cli.policy")
    with pytest.raises(FileNotFoundError):
        safetrack.Policy.load(tmp_path / "nowhere.policy", scenario)


def test_policy_values_interpolate_the_grid():
    policy = safetrack.solve_gpi(safetrack.Scenario(overrides=SMALL_GPI))
    xs, ys, hs = policy.axes
    values = policy.values
    assert len(xs) == 9 and len(hs) == 8
    for layer, i, j, h in [(0, 4, 4, 0), (3, 0, 8, 5), (99, 2, 6, 7)]:
        assert policy.value([xs[i], ys[j], hs[h]], layer) == \
            pytest.approx(values[layer, i, j, h], rel=1e-12)
    # Half way between two x nodes: the mean of their values.
    mid = 0.5 * (xs[3] + xs[4])
    assert policy.value([mid, ys[4], hs[0]], 5) == pytest.approx(
        0.5 * (values[5, 3, 4, 0] + values[5, 4, 4, 0]), rel=1e-12)
    # The heading wraps: -pi and pi are the same error.
    assert policy.value([0.0, 0.0, -np.pi], 0) == \
        pytest.approx(policy.value([0.0, 0.0, np.pi], 0), rel=1e-12)
    with pytest.raises(ValueError, match="phase: expected an integer 0 to 99"):
        policy.value([0, 0, 0], 100)


def test_simulating_with_a_policy_equals_the_gpi_controller(tmp_path):
    scenario = safetrack.Scenario(overrides=SMALL_GPI)
    policy = safetrack.solve_gpi(scenario)
    with_policy = safetrack.simulate(scenario, policy, seed=5, steps=40)
    by_name = safetrack.simulate(scenario, "gpi", seed=5, steps=40)
    assert with_policy.metrics["controller"] == "gpi"
    assert np.array_equal(with_policy.states, by_name.states)
    # A policy file given by gpi.policy is read as the CLI reads it.
    policy.save(tmp_path / "p.policy")
    from_file = safetrack.simulate(
        scenario.copy().set("gpi.policy", str(tmp_path / "p.policy")), "gpi",
        seed=5, steps=40)
    assert np.array_equal(from_file.states, by_name.states)
    with pytest.raises(ValueError, match="solved for another scenario"):
        safetrack.simulate(safetrack.Scenario(), policy, steps=3)


# --- runs from folders and arrays ----------------------------------------------

def test_a_loaded_run_is_its_folder(tmp_path):
    cli("run", "--controller", "cec", "--seed", "6", "--steps", "30",
        "--no-gif", "--no-report", "--no-timing", "--out", tmp_path / "cli")
    run = safetrack.Run.load(tmp_path / "cli")
    fresh = safetrack.simulate(controller="cec", seed=6, steps=30)
    assert np.array_equal(run.states, fresh.states)
    assert np.array_equal(run.controls, fresh.controls)
    assert len(run.plans) == 30 and run.plans[0].shape == (10, 3)
    assert np.array_equal(run.plans[7], fresh.plans[7])
    assert run.metrics == fresh.metrics
    written = run.save(tmp_path / "again")
    for name in written:
        assert (tmp_path / "again" / name).read_bytes() == \
            (tmp_path / "cli" / name).read_bytes(), name
    with pytest.raises(FileNotFoundError):
        safetrack.Run.load(tmp_path / "nowhere")
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="trajectory.csv"):
        safetrack.Run.load(tmp_path / "empty")


def test_arrays_render_as_the_run_they_came_from(tmp_path):
    run = safetrack.simulate(controller="p", seed=3, steps=40)
    from_arrays = safetrack.Run.from_arrays(
        run.states, references=run.references, controls=run.controls,
        times=run.times)
    assert from_arrays.metrics["position_error_mean"] == \
        run.metrics["position_error_mean"]
    assert from_arrays.metrics["controller"] == "external"
    # The run's scenario: its world, and no margin ring for the P controller.
    safetrack.render(run.states, tmp_path / "a.png", references=run.references,
                     controls=run.controls, scenario=run.scenario, step=25,
                     size="300x300")
    run.render(tmp_path / "b.png", step=25, size="300x300")
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()
    # x, y only: the heading is the direction of motion; no reference drawn.
    xy = np.array([[0.0, 0.0], [0.5, 0.0], [0.5, 0.0], [0.5, 0.5]])
    plain = safetrack.Run.from_arrays(xy)
    np.testing.assert_allclose(plain.states[:, 2],
                               [0.0, 0.0, np.pi / 2, np.pi / 2])
    assert plain.metrics["position_error_mean"] is None
    # No scenario, no world: nothing to collide with, so no collision count;
    # no controls, no effort. With the run's scenario, its world counts.
    assert plain.metrics["collisions"] is None
    assert plain.metrics["min_clearance"] is None
    assert plain.metrics["control_effort"] is None
    assert from_arrays.metrics["collisions"] is None
    in_world = safetrack.Run.from_arrays(
        run.states, references=run.references, controls=run.controls,
        times=run.times, scenario=run.scenario)
    assert in_world.metrics["collisions"] == run.metrics["collisions"]
    assert in_world.metrics["min_clearance"] == run.metrics["min_clearance"]
    assert in_world.metrics["clipped_steps"] is None  # no requests given
    # Its report shows what the arrays held, not a controller's settings.
    safetrack.report(plain, tmp_path / "plain_report")
    md = (tmp_path / "plain_report" / "report.md").read_text()
    assert "| `source` | NumPy arrays, 4 samples |" in md
    assert "| `world` | none (no arena, obstacles or collisions) |" in md
    assert "controller.kind" not in md
    assert safetrack.render(xy, tmp_path / "xy.gif", size="200x200") == \
        [str(tmp_path / "xy.gif")]
    with pytest.raises(ValueError, match=r"states: expected shape \(N, 2\) or "
                                         r"\(N, 3\), found \(4,\)"):
        safetrack.Run.from_arrays(np.zeros(4))
    with pytest.raises(ValueError, match=r"references: expected shape \(4, 3\)"):
        safetrack.Run.from_arrays(xy, references=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="times: expected finite, strictly"):
        safetrack.Run.from_arrays(xy, times=[0.0, 1.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="states: expected finite"):
        safetrack.Run.from_arrays([[0.0, np.nan]])


def test_several_runs_in_one_animation(tmp_path):
    cec = safetrack.simulate(controller="cec", seed=4, steps=30)
    p = safetrack.simulate(controller="p", seed=4, steps=30)
    # One run in a list is the plain frame.
    safetrack.render([cec], tmp_path / "one.png", step=10, size="300x300")
    cec.render(tmp_path / "plain.png", step=10, size="300x300")
    assert (tmp_path / "one.png").read_bytes() == \
        (tmp_path / "plain.png").read_bytes()
    safetrack.render({"CEC": cec, "P": p}, tmp_path / "two.png", step=10,
                     size="300x300")
    assert (tmp_path / "two.png").read_bytes() != \
        (tmp_path / "plain.png").read_bytes()
    assert safetrack.render([cec, p], tmp_path / "two.gif",
                            size="300x300") == [str(tmp_path / "two.gif")]
    with pytest.raises(ValueError, match="labels: expected 2 names"):
        safetrack.render([cec, p], tmp_path / "x.gif", labels=["a"])
    with pytest.raises(ValueError, match="top view only"):
        safetrack.render([cec, p], tmp_path / "x.gif", view="3d")
    with pytest.raises(ValueError, match="at most 7 runs"):
        safetrack.render([cec] * 8, tmp_path / "x.gif")
    assert not (tmp_path / "x.gif").exists()
    # A panel each, as --layout grid draws them: the same bytes.
    safetrack.render({"CEC": cec, "P": p}, tmp_path / "grid.png", step=10,
                     size="300x300", layout="grid")
    assert (tmp_path / "grid.png").read_bytes() != \
        (tmp_path / "two.png").read_bytes()
    cec.save(tmp_path / "cec")
    p.save(tmp_path / "p")
    cli("render", tmp_path / "cec", tmp_path / "p", "--label", "CEC",
        "--label", "P", "--layout", "grid", "--step", "10", "--size",
        "300x300", "--out", tmp_path / "grid_cli.png")
    assert (tmp_path / "grid.png").read_bytes() == \
        (tmp_path / "grid_cli.png").read_bytes()
    with pytest.raises(ValueError, match="layout: expected overlay or grid"):
        safetrack.render([cec, p], tmp_path / "x.gif", layout="mosaic")


def test_figures_and_reports_are_the_cli_s(tmp_path):
    cli("run", "--seed", "4", "--steps", "60", "--no-timing", "--no-gif",
        "--out", tmp_path / "cli")
    run = safetrack.Run.load(tmp_path / "cli")
    written = safetrack.figures(run, tmp_path / "figures")
    assert len(written) == 12
    for path in written:
        name = os.path.basename(path)
        assert open(path, "rb").read() == \
            (tmp_path / "cli" / "figures" / name).read_bytes(), name
    (tmp_path / "cli").rename(tmp_path / "page")
    files = safetrack.report(run, tmp_path / "page")
    assert str(tmp_path / "page" / "report.html") in files
    assert (tmp_path / "page" / "figures" / "view3d.png").is_file()
    compared = safetrack.report(
        {"CEC": run, "P": safetrack.simulate(controller="p", seed=4, steps=60)},
        tmp_path / "compared")
    text = (tmp_path / "compared" / "report.md").read_text()
    assert "CEC" in text and "P" in text
    assert all(os.path.isfile(f) for f in compared)


def test_ctrl_c_stops_a_long_call_with_keyboard_interrupt(tmp_path):
    # 2,000 CEC steps at T = 60 take seconds; SIGINT comes after 0.2 s.
    scenario = safetrack.Scenario(overrides={"cec.horizon": 60})
    timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        safetrack.simulate(scenario, "cec", steps=2000)
    assert time.monotonic() - start < 1.5
    timer.join()
    # Python's own handler is back: the next Ctrl-C is Python's.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    # A GIF in progress stops too, and leaves no file.
    run = safetrack.simulate(controller="p")
    timer = threading.Timer(0.1, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        run.render(tmp_path / "stopped.gif", size="1600x1600")
    timer.join()
    assert not (tmp_path / "stopped.gif").exists()


def test_the_gil_is_released_while_a_gif_is_drawn(tmp_path):
    run = safetrack.simulate(controller="p", seed=1)
    elapsed, ticks = gil_probe.ticks_during(
        lambda: run.render(tmp_path / "long.gif", size="600x600"))
    assert elapsed > 0.1 and ticks > 10, (elapsed, ticks)


# --- the pytest plugin -----------------------------------------------------------

pytest_plugins = ["pytester"]

PLUGIN_TEST = '''
import safetrack

def test_course(trajectory_snapshot):
    run = safetrack.simulate(controller="cec", seed=SEED, steps=20)
    trajectory_snapshot.assert_match(run, "cec_course")
'''


def test_the_pytest_plugin_updates_matches_and_fails(pytester):
    pytester.makepyfile(test_course=PLUGIN_TEST.replace("SEED", "4"))
    plugin = ["-p", "safetrack.pytest_plugin", "-p", "no:cacheprovider"]
    missing = pytester.runpytest(*plugin)
    missing.assert_outcomes(failed=1)
    missing.stdout.fnmatch_lines(["*no golden for snapshot 'cec_course'*"
                                  "--safetrack-update*"])
    updated = pytester.runpytest(*plugin, "--safetrack-update")
    updated.assert_outcomes(passed=1)
    golden = pytester.path / "__snapshots__" / "test_course" / "cec_course"
    assert sorted(os.listdir(golden)) == ["metrics.json", "plan.csv",
                                          "scenario.toml",
                                          "trajectory.csv"]
    pytester.runpytest(*plugin).assert_outcomes(passed=1)
    # Another seed: the test fails with the CLI's report and its diffs.
    pytester.makepyfile(test_course=PLUGIN_TEST.replace("SEED", "5"))
    diffs = pytester.path / "diffs"
    failed = pytester.runpytest(*plugin, "--safetrack-diff-dir", str(diffs))
    failed.assert_outcomes(failed=1)
    failed.stdout.fnmatch_lines(["*snapshot 'cec_course' does not match*",
                                 "*DIFFERS*", "*diff figures: *diffs*"])
    assert (diffs / "test_course" / "cec_course").is_dir()
    # The golden is untouched by a failing check.
    pytester.makepyfile(test_course=PLUGIN_TEST.replace("SEED", "4"))
    pytester.runpytest(*plugin).assert_outcomes(passed=1)


# --- sweeps ------------------------------------------------------------------------

def test_a_sweep_from_python_is_the_cli_s(tmp_path):
    sweep_file = tmp_path / "horizons.toml"
    sweep_file.write_text('name = "horizons"\nseeds = 2\n'
                          '[[case]]\nname = "short"\nset = ["cec.horizon=4"]\n'
                          '[[case]]\nname = "gpi"\nset = ["controller.kind=gpi",'
                          ' "gpi.error_points=[9, 9]", "gpi.heading_points=8",'
                          ' "gpi.lookahead_v_points=5", "gpi.lookahead_w_points=5"]\n'
                          '[[grid]]\nkey = "time.duration"\nvalues = [5, 10]\n')
    here = tmp_path / "here"
    here.mkdir()
    cli("sweep", sweep_file, "--no-timing", "--jobs", "2", "--out",
        tmp_path / "cli", cwd=here)
    cwd = os.getcwd()
    os.chdir(here)
    try:
        result = safetrack.sweep(sweep_file, out=tmp_path / "py", jobs=1)
    finally:
        os.chdir(cwd)
    for name in ("runs.csv", "summary.md", "summary.json", "plan.json",
                 "figures/metric_by_case-starter_error_wrapped.svg",
                 "figures/trajectories.png"):
        assert (tmp_path / "py" / name).read_bytes() == \
            (tmp_path / "cli" / name).read_bytes(), name
    assert sorted(os.listdir(here)) == ["out"]  # the CLI's GPI cache only
    assert result.executed == 8 and len(result.records["seed"]) == 8
    assert result.records["case"][0] == "short time.duration=5"
    errors = result.by_case("position_error_mean")
    assert set(errors) == {"short time.duration=5", "short time.duration=10",
                           "gpi time.duration=5", "gpi time.duration=10"}
    assert all(len(v) == 2 for v in errors.values())
    assert result.figures == ["metric_by_case-starter_error_wrapped",
                              "trajectories"]
    # Run again into the same folder: everything is already recorded.
    again = safetrack.sweep(sweep_file, out=tmp_path / "py")
    assert again.executed == 0 and again.recorded == 8
    # More seeds grow it: only the new seed runs.
    grown = safetrack.sweep(sweep_file, out=tmp_path / "py", seeds=range(1, 4))
    assert grown.executed == 4 and grown.recorded == 8
    assert list(grown.records["seed"][:3]) == [1, 2, 3]
    upper = safetrack.sweep(sweep_file, out=tmp_path / "upper",
                            seeds=range(3, 5), measure_time=True,
                            timing_jobs=1, figures=False)
    assert list(upper.records["seed"][:2]) == [3, 4]
    assert "measured one run at a time" in upper.summary
    with pytest.raises(ValueError, match=r"seeds: with a sweep file"):
        safetrack.sweep(sweep_file, out=tmp_path / "never", seeds=range(0, 3))
    with pytest.raises(ValueError, match=r"timing_jobs: expected an integer"):
        safetrack.sweep(sweep_file, out=tmp_path / "never", timing_jobs=-1)


def test_a_sweep_built_from_arguments():
    import tempfile
    with tempfile.TemporaryDirectory() as out:
        result = safetrack.sweep(
            out=out, scenario=safetrack.Scenario(overrides={"time.duration": 10}),
            cases={"T=4": {"cec.horizon": 4}, "T=8": {"cec.horizon": 8}},
            grid={"cec.gamma": [0.8, 0.95]}, seeds=[3, 5],
            metrics=["position_error_mean"], figures=False)
        assert len(result.records["seed"]) == 8
        assert list(result.records["seed"][:2]) == [3, 5]
        run = safetrack.simulate(safetrack.Scenario(overrides={
            "time.duration": 10, "cec.horizon": 8, "cec.gamma": 0.95}),
            "cec", seed=5)
        assert result.by_case("position_error_mean")["T=8 cec.gamma=0.95"][1] \
            == run.metrics["position_error_mean"]
        assert result.figures == [] and "position_error_mean" in result.summary
        # A column per grid axis, as runs.csv has it: case-major, 2 seeds.
        np.testing.assert_array_equal(result.records["cec.gamma"],
                                      [0.8, 0.8, 0.95, 0.95] * 2)
    with pytest.raises(ValueError, match=r"cec\.horizn: unknown key"):
        safetrack.sweep(out=out, cases={"bad": {"cec.horizn": 3}})


def _png_size(path):
    """A PNG's width and height in pixels, from its IHDR chunk."""
    data = open(path, "rb").read(24)
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def test_figures_reports_and_sweeps_take_the_cli_s_figure_styles(tmp_path):
    cli("run", "--seed", "4", "--steps", "60", "--no-timing", "--no-gif",
        "--out", tmp_path / "cli")
    cli("report", tmp_path / "cli", "--figure-style", "column",
        "--out", tmp_path / "cli-column")
    run = safetrack.Run.load(tmp_path / "cli")
    # A preset by name: the command line's bytes; 3.5 in at 300 dpi.
    written = safetrack.figures(run, tmp_path / "column", style="column")
    for path in written:
        name = os.path.basename(path)
        assert open(path, "rb").read() == \
            (tmp_path / "cli-column" / "figures" / name).read_bytes(), name
    assert _png_size(tmp_path / "column" / "trajectory.png")[0] == 1050
    # The [figures] keys as a mapping, NumPy numbers included.
    safetrack.report(run, tmp_path / "page",
                     style={"style": "page", "width": "89mm",
                            "font_size": np.float64(7), "dpi": np.int64(100),
                            "text_as_text": True})
    # 89 mm is 253 pt, at 100 dpi.
    assert _png_size(tmp_path / "page" / "figures" / "trajectory.png")[0] \
        == round(253 * 100 / 72)
    cli("report", tmp_path / "cli", "--figure-style", "page", "--figure-width",
        "89mm", "--font-size", "7", "--dpi", "100", "--text-as-text",
        "--out", tmp_path / "cli-page")
    for name in os.listdir(tmp_path / "cli-page" / "figures"):
        assert (tmp_path / "page" / "figures" / name).read_bytes() == \
            (tmp_path / "cli-page" / "figures" / name).read_bytes(), name
    assert "<text" in (tmp_path / "page" / "figures" /
                       "trajectory.svg").read_text()
    with pytest.raises(ValueError, match=r"style: width: expected a length"):
        safetrack.figures(run, tmp_path / "never", style={"width": "3.5 in"})
    with pytest.raises(ValueError, match=r"style: colour: unknown key"):
        safetrack.figures(run, tmp_path / "never", style={"colour": "red"})
    with pytest.raises(ValueError, match=r"style: dpi: expected a number"):
        safetrack.figures(run, tmp_path / "never", style={"dpi": 5})
    with pytest.raises(TypeError, match=r"style: expected None, a style"):
        safetrack.figures(run, tmp_path / "never", style=3)
    assert not (tmp_path / "never").exists()
    # A sweep's figures: the metrics and the style asked, over its file.
    sweep_file = tmp_path / "grid.toml"
    sweep_file.write_text('name = "grid"\nseeds = 2\n'
                          'set = ["controller.kind=p", "time.duration=5"]\n'
                          'metrics = ["position_error_mean", "collisions"]\n'
                          '[[grid]]\nkey = "p.k_v"\nvalues = [0.3, 0.9]\n')
    cli("sweep", sweep_file, "--no-timing", "--figure-metric", "all",
        "--figure-style", "column", "--text-as-text", "--out",
        tmp_path / "cli-sweep")
    result = safetrack.sweep(sweep_file, out=tmp_path / "py-sweep",
                             figure_metrics="all",
                             figure_style={"style": "column",
                                           "text_as_text": True})
    assert result.figures == ["metric_by_case-position_error_mean",
                              "metric_by_case-collisions", "trajectories"]
    for name in os.listdir(tmp_path / "cli-sweep" / "figures"):
        assert (tmp_path / "py-sweep" / "figures" / name).read_bytes() == \
            (tmp_path / "cli-sweep" / "figures" / name).read_bytes(), name
    with pytest.raises(ValueError, match=r'figure_metrics: "nope" is not a '
                       r"summarized metric"):
        safetrack.sweep(sweep_file, out=tmp_path / "never",
                        figure_metrics=["nope"])
    with pytest.raises(ValueError, match=r"figure_style: style: expected"):
        safetrack.sweep(sweep_file, out=tmp_path / "never",
                        figure_style="poster")
    assert not (tmp_path / "never").exists()
