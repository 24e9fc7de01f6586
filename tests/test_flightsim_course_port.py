"""The flightsim form's answer key flown by quadgrader and by the course's own stepping, and on
every scenario of the form; its starter fails as the course's starter does.

tests/course_flightsim_port.py steps the course's simulator as its published rules say (clip,
to_TM, scipy's RK45 per 2 ms step, its stop rule), independent of quadgrader's integrator; on
the course's cube both must end complete within one control step of each other.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from grader.grade.pipeline import run_scenario
from grader.scenarios import load_scenarios

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from course_flightsim_port import CRAZYFLIE, fly_course  # noqa: E402

KEY = ROOT / "submissions" / "reference-flightsim"
STARTER = ROOT / "submissions" / "starter-flightsim"


def _load(name):
    import importlib.util
    spec = importlib.util.spec_from_file_location(f"key_{name}", KEY / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


FORM_SCENARIOS = load_scenarios([ROOT / "scenarios" / "flightsim"], include_hidden=True)


@pytest.fixture(scope="module")
def key_entries():
    return {s.name: run_scenario(KEY, s, in_process=True).entry for s in FORM_SCENARIOS}


@pytest.mark.parametrize("name", sorted(s.name for s in FORM_SCENARIOS))
def test_the_answer_key_passes_every_scenario_of_the_form_with_a_margin(key_entries, name):
    e = key_entries[name]
    assert e["verdict"] == "ok" and e["points"] == e["max_points"], e["reasons"]
    assert all(c["passed"] for c in e["checks"])
    for key, limit in e["thresholds"].items():  # every threshold at least 1.5 times the key's figure
        metric = {"max_peak_error_m": "max_error_m"}.get(key, key[len("max_"):])
        assert e["metrics"][metric] <= limit / 1.5, (key, e["metrics"][metric], limit)


def test_the_starter_fails_as_the_course_starter_does():
    # zero motor speeds: it falls, on the grader's trajectory and on its own; its own trajectory stays
    # at the origin, which misses the cube's waypoints (said beside the fall)
    hover = next(s for s in FORM_SCENARIOS if s.name == "cf_hover")
    e = run_scenario(STARTER, hover, in_process=True).entry
    assert e["verdict"] == "fly_away" and e["message"].startswith("the quadrotor fell"), e["message"]
    cube = next(s for s in FORM_SCENARIOS if s.name == "cube")
    e = run_scenario(STARTER, cube, in_process=True).entry
    assert e["verdict"] == "fly_away" and any("does not pass waypoint 2" in r for r in e["reasons"]), e["reasons"]


def test_the_answer_key_completes_the_cube_as_the_course_simulator_does(key_entries):
    scenario = next(s for s in FORM_SCENARIOS if s.name == "cube")
    ours = key_entries["cube"]
    assert ours["verdict"] == "ok", ours["message"]
    ctrl, traj = _load("se3_control"), _load("waypoint_traj")
    start = {"x": np.zeros(3), "v": np.zeros(3), "q": np.array([0.0, 0.0, 0.0, 1.0]), "w": np.zeros(3)}
    status, t_end, _ = fly_course(ctrl.SE3Control(dict(CRAZYFLIE)), traj.WaypointTraj(np.array(scenario.points)),
                                  start)
    assert status == "complete"
    assert abs(ours["metrics"]["completion_time_s"] - t_end) <= 1 / 500 + 1e-9, (ours["metrics"], t_end)
