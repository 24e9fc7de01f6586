"""The flightsim form's answer key flown by quadgrader and by the course's own stepping.

tests/course_flightsim_port.py steps the course's simulator as its published rules say (clip,
to_TM, scipy's RK45 per 2 ms step, its stop rule), independent of quadgrader's integrator; on
the course's cube both must end complete within one control step of each other.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from grader.grade.pipeline import run_scenario
from grader.scenarios import load_scenario

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from course_flightsim_port import CRAZYFLIE, fly_course  # noqa: E402

KEY = ROOT / "submissions" / "reference-flightsim"


def _load(name):
    import importlib.util
    spec = importlib.util.spec_from_file_location(f"key_{name}", KEY / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_answer_key_completes_the_cube_as_the_course_simulator_does():
    scenario = load_scenario(ROOT / "scenarios" / "flightsim" / "public" / "cube.yaml")
    ours = run_scenario(KEY, scenario, in_process=True).entry
    assert ours["verdict"] == "ok", ours["message"]
    ctrl, traj = _load("se3_control"), _load("waypoint_traj")
    start = {"x": np.zeros(3), "v": np.zeros(3), "q": np.array([0.0, 0.0, 0.0, 1.0]), "w": np.zeros(3)}
    status, t_end, _ = fly_course(ctrl.SE3Control(dict(CRAZYFLIE)), traj.WaypointTraj(np.array(scenario.points)),
                                  start)
    assert status == "complete"
    assert abs(ours["metrics"]["completion_time_s"] - t_end) <= 1 / 500 + 1e-9, (ours["metrics"], t_end)
