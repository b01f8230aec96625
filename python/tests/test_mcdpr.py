# SPDX-License-Identifier: BSD-3-Clause
"""The Python module against the C++ library: shapes, units, errors, planning, interruption."""
import json
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import mcdpr

EXAMPLES = os.environ["MCDPR_EXAMPLES_DIR"]
SCENARIO1 = os.path.join(EXAMPLES, "mopick_scenario1.yaml")


@pytest.fixture(scope="module")
def scenario():
    return mcdpr.load_scenario(SCENARIO1)


def random_configurations(rng, n, p):
    platform = np.column_stack(
        [rng.uniform(1.0, 2.0, n), rng.uniform(1.0, 2.0, n), rng.uniform(0.5, 1.2, n)]
    )
    bases = platform[:, None, :2] + rng.uniform(-1.5, 1.5, (n, p, 2))
    headings = rng.uniform(-np.pi, np.pi, (n, p))
    return platform, bases, headings


def test_scenario_properties(scenario):
    assert scenario.name == "mopick_scenario1"
    assert scenario.num_bases == 4
    assert scenario.steps == 47


def test_capacity_margin_equals_evaluate_and_has_shape_n(scenario):
    rng = np.random.default_rng(1)
    platform, bases, headings = random_configurations(rng, 500, scenario.num_bases)
    mu = mcdpr.capacity_margin(scenario, platform, bases, headings)
    assert mu.shape == (500,)
    full = mcdpr.evaluate(scenario, platform, bases, headings)
    # The allocation-free margin and the full evaluation are the same C++ computation.
    np.testing.assert_array_equal(mu, full["mu"])
    assert full["tensions"].shape == (500, 4)
    assert full["tension_intervals"].shape == (500, 4, 2)
    assert full["tipping_moments"].shape == (500, 4)
    assert full["facet"].shape == (500,) and full["feasible"].dtype == bool
    # Feasible poses have mu >= 0 and a tension vector within the intervals.
    ok = full["feasible"]
    assert ok.any() and (~ok).any()
    assert (full["mu"][ok] >= 0).all()
    t, iv = full["tensions"][ok], full["tension_intervals"][ok]
    assert (t >= iv[..., 0] - 1e-9).all() and (t <= iv[..., 1] + 1e-9).all()


def test_headings_default_to_zero(scenario):
    rng = np.random.default_rng(2)
    platform, bases, _ = random_configurations(rng, 20, 4)
    np.testing.assert_array_equal(
        mcdpr.capacity_margin(scenario, platform, bases),
        mcdpr.capacity_margin(scenario, platform, bases, np.zeros((20, 4))),
    )


def test_wrong_shapes_and_nan_raise_value_error(scenario):
    with pytest.raises(ValueError, match=r"bases: expected shape \(3, 4, 2\), got \(3, 3, 2\)"):
        mcdpr.capacity_margin(scenario, np.ones((3, 3)), np.ones((3, 3, 2)))
    with pytest.raises(ValueError, match=r"platform: expected shape \(n, 3\)"):
        mcdpr.capacity_margin(scenario, np.ones((3, 2)), np.ones((3, 4, 2)))
    platform = np.ones((2, 3))
    platform[1, 2] = np.nan
    with pytest.raises(ValueError, match="configuration 1: pz: nan is not a finite number"):
        mcdpr.capacity_margin(scenario, platform, np.ones((2, 4, 2)))
    # Magnitudes beyond the scenario files' own limits are refused too, with what they are.
    bases = np.ones((1, 4, 2))
    bases[0, 1, 0] = 1e300
    for call in (mcdpr.capacity_margin, mcdpr.evaluate):
        with pytest.raises(ValueError, match="configuration 0: b2x: 1e[+]300 is beyond the limit"):
            call(scenario, np.ones((1, 3)), bases)
    with pytest.raises(ValueError, match="configuration 0: b1 heading: 1e[+]300 is beyond"):
        mcdpr.capacity_margin(scenario, np.ones((1, 3)), np.ones((1, 4, 2)),
                              np.full((1, 4), 1e300))


def scenario_dict():
    """Scenario 1 as a dict, read by PyYAML (Debian's python3-yaml)."""
    import yaml

    with open(SCENARIO1) as f:
        return yaml.safe_load(f)


def test_a_dict_is_a_scenario_and_bad_keys_name_their_path():
    d = scenario_dict()
    assert mcdpr.scenario_from_dict(d).steps == 47
    d["robot"]["cables"]["tension_max"] = -5
    with pytest.raises(ValueError, match="robot.cables"):
        mcdpr.scenario_from_dict(d)


def test_dict_values_json_cannot_hold_are_named_or_converted():
    d = scenario_dict()
    d["task"]["start"] = np.array(d["task"]["start"])  # numpy arrays become lists
    d["robot"]["platform"]["mass"] = np.float64(d["robot"]["platform"]["mass"])
    assert mcdpr.scenario_from_dict(d).name == "mopick_scenario1"
    for value, type_name in ((b"1.2", "bytes"), ({1.2}, "set")):
        d = scenario_dict()
        d["robot"]["bases"][1]["start"] = value
        with pytest.raises(mcdpr.ScenarioError,
                           match=r"robot\.bases\[1\]\.start: a value of type " + type_name):
            mcdpr.scenario_from_dict(d)


def test_a_bad_file_raises_scenario_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: mcdpr-scenario/1\nname: x\n")
    with pytest.raises(mcdpr.ScenarioError, match="bad.yaml"):
        mcdpr.load_scenario(str(bad))
    assert issubclass(mcdpr.ScenarioError, ValueError)
    # The system would read a path up to its first NUL, another file than the one named.
    with pytest.raises(mcdpr.ScenarioError, match="holds a NUL character at position"):
        mcdpr.load_scenario(SCENARIO1 + "\0anything")


def test_the_paper_formulation_plans_scenario_one(scenario, tmp_path):
    seen = []
    plan = mcdpr.plan(
        scenario,
        formulation="paper",
        starts=1,
        repairs=0,
        progress=lambda it, obj, viol, t: seen.append(it),
    )
    assert plan.status == "infeasible"  # no repair: the motion between nodes breaks limits
    assert plan.violations == []  # the nodes themselves hold every constraint
    assert plan.motion_violations
    assert plan.objective == pytest.approx(-156.708211, abs=1e-6)
    assert seen and seen[-1] == plan.solver["iterations"]
    nodes = plan.nodes
    assert nodes["platform"].shape == (47, 3)
    assert nodes["bases"].shape == (47, 4, 2)
    assert nodes["headings"].shape == (47, 4)
    assert plan.mu.shape == (47,) and plan.tensions.shape == (47, 4)
    # The node margins are the module's own evaluation of the nodes.
    np.testing.assert_allclose(
        plan.mu,
        mcdpr.capacity_margin(scenario, nodes["platform"], nodes["bases"], nodes["headings"]),
        rtol=0,
        atol=1e-12,
    )
    motion = plan.motion
    s = motion["t"].shape[0]
    assert motion["t"][-1] == pytest.approx(46 * scenario.dt)
    assert motion["wheel_speeds"].shape == (s, 4, 2) and motion["cable_lengths"].shape == (s, 4)
    plan.write(str(tmp_path / "out"))
    written = json.loads((tmp_path / "out" / "plan.json").read_text())
    assert written["status"] == "infeasible" and len(written["nodes"]) == 47
    assert (tmp_path / "out" / "wheels.csv").read_text().startswith("t_s,M1_left_rad_s")
    # A folder that cannot be made: FileError (an OSError) naming it, and nothing left.
    (tmp_path / "a_file").write_text("")
    with pytest.raises(mcdpr.FileError, match="a_file/sub: cannot make the output folder"):
        plan.write(str(tmp_path / "a_file" / "sub"), plots=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file", "out"]


def test_bad_options_raise_value_error(scenario):
    with pytest.raises(ValueError, match="formulation: 'fast'"):
        mcdpr.plan(scenario, formulation="fast")
    with pytest.raises(ValueError, match="starts: 65 is out of range"):
        mcdpr.plan(scenario, starts=65)
    with pytest.raises(ValueError, match="rate"):
        mcdpr.plan(scenario, rate=float("nan"))


def test_ctrl_c_interrupts_a_solve(scenario):
    # SIGINT to the process 0.5 s into the drive solve (seconds long): KeyboardInterrupt soon.
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        mcdpr.plan(scenario, starts=1)
    timer.join()


def test_a_progress_callback_can_stop_the_solve(scenario):
    plan = mcdpr.plan(scenario, formulation="paper", starts=1, repairs=0,
                      progress=lambda it, *_: it < 3)
    assert plan.solver["iterations"] == 3
    assert plan.status in ("failed", "feasible", "infeasible")


@pytest.mark.skipif(not hasattr(mcdpr, "simulate"), reason="built without MuJoCo")
def test_the_drive_plan_of_scenario_one_validates_in_mujoco(scenario, tmp_path):
    plan = mcdpr.plan(scenario, formulation="drive", starts=1)
    assert plan.status == "optimal"
    run = mcdpr.simulate(plan)
    assert run["valid"], run["failures"]
    assert run["max_error"] < 0.01
    n = run["t"].shape[0]
    assert run["platform"].shape == (n, 3) and run["tensions"].shape == (n, 4)
    assert run["t"][-1] == pytest.approx(plan.motion["t"][-1])
    assert run["contacts"] == [] and run["tipped"] == []
    # Its folder is the one `mcdpr plan` writes: `mcdpr simulate` runs it as it stands.
    out = tmp_path / "drive"
    plan.write(str(out))
    with open(SCENARIO1) as f:
        assert (out / "scenario.yaml").read_text() == f.read()
    for name in ("plan.json", "trajectory.csv", "wheels.csv", "cables.csv", "report.html",
                 "paths.png", "velocities.svg", "margin.png"):
        assert (out / name).stat().st_size > 0, name
    page = (out / "report.html").read_text()
    assert "<h2>Summary</h2>" in page and 'src="data:image/png;base64,' in page
    if "MCDPR_BINARY" in os.environ:
        done = subprocess.run([os.environ["MCDPR_BINARY"], "simulate", str(out), "-q"],
                              capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        assert json.loads((out / "sim.json").read_text())["failures"] == []


def test_the_paper_formulation_plans_scenario_two_and_writes_without_plots(tmp_path):
    s2 = mcdpr.load_scenario(os.path.join(EXAMPLES, "mopick_scenario2.yaml"))
    plan = mcdpr.plan(s2, formulation="paper")
    # Its nodes hold every constraint; its motion is judged like any other, and the bases, which
    # the paper moves as points, turn faster than their wheels can accelerate.
    assert plan.violations == []
    assert plan.status == "infeasible"
    assert plan.motion_violations
    assert all("wheel acceleration" in m for m in plan.motion_violations), plan.motion_violations
    assert plan.nodes["platform"].shape == (81, 3) and plan.tensions.shape == (81, 4)
    assert plan.solver["starts"] and len(plan.solver["starts"]) == 3
    plan.write(str(tmp_path / "paper"), plots=False)
    names = sorted(p.name for p in (tmp_path / "paper").iterdir())
    assert names == ["cables.csv", "plan.json", "report.html", "scenario.yaml", "trajectory.csv",
                     "wheels.csv"]
    assert "<img" not in (tmp_path / "paper" / "report.html").read_text()
