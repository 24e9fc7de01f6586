"""The shipped scenarios, flown in-process: the answer key passes each, the starter falls on each."""
from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

from grader.scenarios import load_scenarios
from grader.scoring import check_trajectory, compute_metrics, sample_times, score_scenario, total
from reference import LocalPilot, PilotFault, trajectories

ROOT = Path(__file__).resolve().parents[1]
ANSWER_KEY = ROOT / "submissions" / "reference"
STARTER = ROOT / "submissions" / "starter"
# the function form's scenarios (the flightsim form's answer key and starter: test_flightsim_course_port.py)
SCENARIOS = [s for s in load_scenarios([ROOT / "scenarios"], include_hidden=True) if s.form == "functions"]


def load(submission: Path, module: str):
    spec = importlib.util.spec_from_file_location(f"{submission.name}_{module}", submission / f"{module}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return getattr(mod, module)


def grade(scenario, controller, trajectory=None) -> dict:
    """One scenario's scored entry: spec checks on a student trajectory, the flight, metrics, score."""
    pilot = LocalPilot(controller, trajectory, scenario.controller_params())
    checks, result, fault = [], None, None
    try:
        if scenario.spec:
            times = sample_times(scenario)
            start, stop = pilot.endpoints()
            checks = check_trajectory(scenario.spec, times, pilot.sample(times), start, stop)
        result = scenario.fly(pilot)
    except PilotFault as f:
        fault = (f.status, f.message)
    metrics = compute_metrics(result) if result is not None else None
    return score_scenario(scenario, fault=fault, result=result, metrics=metrics, checks=checks)


def submission_trajectory(submission: Path, scenario):
    return load(submission, scenario.trajectory_module) if scenario.trajectory_source == "student" else None


@pytest.fixture(scope="module")
def answer_key_entries():
    controller = load(ANSWER_KEY, "controller")
    return {s.name: grade(s, controller, submission_trajectory(ANSWER_KEY, s)) for s in SCENARIOS}


@pytest.mark.parametrize("name", [s.name for s in SCENARIOS])
def test_the_answer_key_passes_with_full_points(answer_key_entries, name):
    e = answer_key_entries[name]
    assert e["verdict"] == "ok", e["reasons"]
    assert e["points"] == e["max_points"] and e["reasons"] == []
    assert all(c["passed"] for c in e["checks"])
    # a fair margin: every threshold at least 1.5 times the answer key's figure
    for key, limit in e["thresholds"].items():
        metric = {"max_peak_error_m": "max_error_m"}.get(key, key[len("max_"):])
        assert e["metrics"][metric] <= limit / 1.5, (key, e["metrics"][metric], limit)


def test_the_answer_key_scores_the_maximum(answer_key_entries):
    score, max_score, passed = total(list(answer_key_entries.values()))
    assert passed and score == max_score == sum(s.scoring.points for s in SCENARIOS)


@pytest.mark.parametrize("name", [s.name for s in SCENARIOS])
def test_the_starter_falls_on_every_scenario(name):
    scenario = next(s for s in SCENARIOS if s.name == name)
    e = grade(scenario, load(STARTER, "controller"), submission_trajectory(STARTER, scenario))
    assert (e["verdict"], e["passed"], e["points"]) == ("fly_away", False, 0.0)
    assert e["message"].startswith("the quadrotor fell") and e["reasons"][0] == e["message"]


def test_a_slow_helix_loses_part_of_the_speed_credit():
    scenario = next(s for s in SCENARIOS if s.name == "helix")
    slow = trajectories.make("helix", duration=13.0)  # a correct helix, only slower than full credit allows
    e = grade(scenario, load(ANSWER_KEY, "controller"), slow)
    assert e["verdict"] == "ok"
    assert 0.7 * e["max_points"] < e["points"] < e["max_points"]
    assert len(e["reasons"]) == 1 and e["reasons"][0].startswith("speed credit: completion time 1")


def handout_controller(qd, t, qn, params):
    """The handout's linearised controller (eq. 10, 14-17) with hand-tuned gains: what a sound student writes."""
    kp, kd = np.array([5.0, 5.0, 8.0]), np.array([4.0, 4.0, 5.0])
    kp_att, kd_att = np.array([150.0, 150.0, 40.0]), np.array([15.0, 15.0, 8.0])
    q = qd[qn]
    acc = q.acc_des + kd * (q.vel_des - q.vel) + kp * (q.pos_des - q.pos)
    psi = q.yaw_des
    roll = (acc[0] * math.sin(psi) - acc[1] * math.cos(psi)) / params.gravity
    pitch = (acc[0] * math.cos(psi) + acc[1] * math.sin(psi)) / params.gravity
    e = np.array([roll, pitch, psi]) - q.euler
    e[2] = (e[2] + math.pi) % (2 * math.pi) - math.pi
    M = np.asarray(params.I) @ (kp_att * e + kd_att * (np.array([0.0, 0.0, q.yawdot_des]) - q.omega))
    return params.mass * (params.gravity + acc[2]), M


@pytest.mark.parametrize("name", [s.name for s in SCENARIOS])
def test_a_sound_handout_controller_passes_every_scenario(name):
    scenario = next(s for s in SCENARIOS if s.name == name)
    e = grade(scenario, handout_controller, submission_trajectory(ANSWER_KEY, scenario))
    assert e["verdict"] == "ok", e["reasons"]
    assert e["points"] >= 0.8 * e["max_points"]
