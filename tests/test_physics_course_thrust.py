"""thrust_limits: course, the course simulator's thrust rule: against a port of the rule written
here, and against the physics it leaves out (the yaw moment that takes thrust away)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from grader.grade.pipeline import grade_submission
from grader.sandbox import probe_isolation, strict_possible
from grader.scenarios import ScenarioError, load_scenario, load_scenarios
from reference import nanoplus, simulate

ROOT = Path(__file__).resolve().parents[1]
COURSE = load_scenarios([ROOT / "scenarios" / "course"], include_hidden=False)


def course_rule(F, M, params):
    """The course's quadEOM, as its Matlab reads: rotor thrusts from F and the roll and pitch
    moments, each clamped to [minF/4, maxF/4], then F and those moments again; yaw as asked."""
    L = params.arm_length
    A = np.array([[0.25, 0, -0.5 / L], [0.25, 0.5 / L, 0], [0.25, 0, 0.5 / L], [0.25, -0.5 / L, 0]])
    B = np.array([[1, 1, 1, 1], [0, L, 0, -L], [-L, 0, L, 0]])
    thrusts = np.clip(A @ np.array([F, M[0], M[1]]), params.minF / 4, params.maxF / 4)
    F_out, M1, M2 = B @ thrusts
    return F_out, np.array([M1, M2, M[2]])


@pytest.mark.skipif(not strict_possible(probe_isolation()), reason="no strict sandbox on this host")
def test_the_matlab_answer_key_gets_the_course_rules_forces_at_every_tick(tmp_path):
    helix = next(s for s in COURSE if s.name == "course_helix")
    artifacts: dict = {}
    results = grade_submission(ROOT / "submissions" / "reference-matlab", [helix], tmp_path, write=False,
                               artifacts_out=artifacts)
    assert results["scenarios"][0]["verdict"] == "ok"
    flight = artifacts["course_helix"].result
    params = helix.vehicle_params()
    assert len(flight.time) > 4000
    for k in range(len(flight.time)):
        F, M = course_rule(flight.commanded_thrust[k], flight.commanded_moment[k], params)
        assert abs(flight.thrust[k] - F) <= 1e-12 and np.max(np.abs(flight.moment[k] - M)) <= 1e-12, k


def constant(F, M):
    return lambda qd, t, qn, params: (F, M)


def stay(t, qn):
    return {"pos": np.zeros(3), "vel": np.zeros(3), "acc": np.zeros(3), "yaw": 0.0, "yawdot": 0.0}


@pytest.mark.parametrize("limits", ["per_rotor", "course"])
def test_a_yaw_demand_beyond_reach_changes_the_thrust_only_on_the_real_vehicle(limits):
    """Hover thrust with 1 N m of yaw (twenty times the rotors' reach): the physics clamps the rotors
    at their limits, rotors 1 and 3 at the top, 2 and 4 at the bottom, so the lift becomes
    (maxF + minF)/2, 1.275 m g, and the vehicle climbs; the course's rule keeps the thrust asked
    for and turns the vehicle at invI M."""
    from reference.loop import fly
    from reference.pilot import LocalPilot
    p = nanoplus()
    pilot = LocalPilot(constant(p.weight, np.array([0.0, 0.0, 1.0])), stay, p.student_params("ideal"))
    from reference.loop import Termination
    r = fly(pilot, p, termination=Termination(t_final=0.1, fly_away_m=100.0, max_spin=1e4, min_time=10.0),
            motors="ideal", thrust_limits=limits)
    # the course's allocation leaves yaw out, so no rotor saturates there
    assert r.saturated[0] == (0 if limits == "course" else 4)
    if limits == "course":
        # F held, yaw as asked: omega_z grows at invI @ M (off-diagonal terms included)
        assert r.thrust[0] == pytest.approx(p.weight, rel=1e-12)
        assert r.moment[0][2] == 1.0
        expected = (p.invI @ np.array([0.0, 0.0, 1.0]))[2] * r.time[-1]
        assert r.omega[-1][2] == pytest.approx(expected, rel=1e-3)
        # the thrust still holds it up: the off-diagonal Ixz rolls it a little (invI[0, 2] M3 is
        # about -27 rad/s^2), which costs a few micrometres in 0.1 s
        assert abs(r.pos[-1][2]) < 1e-4
    else:
        half = (p.maxF + p.minF) / 2
        assert r.thrust[0] == pytest.approx(half, rel=1e-9) and r.moment[0][2] == pytest.approx(
            2 * p.gamma * (p.maxF - p.minF) / 4, rel=1e-9)
        climb = 0.5 * (half / p.mass - p.gravity) * r.time[-1] ** 2  # while it has barely turned
        assert r.pos[-1][2] == pytest.approx(climb, rel=0.01)


def test_the_course_rule_goes_with_ideal_motors_and_a_calm_world(tmp_path):
    base = "name: c\nvisibility: public\ntrajectory: {source: reference, name: hover}\nthrust_limits: course\n"
    for extra, where, words in (("motors: first_order\n", ":4: thrust_limits", "ideal motors"),
                                ("wind: {velocity: [1, 0, 0]}\n", ":5: wind", "no wind"),
                                ("motors: ideal\nlatency: {command_ticks: 2}\n", "latency.command_ticks",
                                 "no command delay")):
        path = tmp_path / "c.yaml"
        path.write_text(base + extra)
        with pytest.raises(ScenarioError) as err:
            load_scenario(path)
        assert where in str(err.value) and words in str(err.value), str(err.value)
    path = tmp_path / "ok.yaml"
    path.write_text(base + "latency: {state_ticks: 1}\n")
    assert load_scenario(path).thrust_limits == "course"
    with pytest.raises(ValueError, match="ideal motors"):
        simulate(constant(1.0, [0, 0, 0]), stay, nanoplus(), t_final=0.1, motors="first_order",
                 thrust_limits="course")


def test_the_course_scenarios_say_what_they_fly():
    from grader.scenarios.conditions import conditions
    assert {s.name for s in COURSE} == {"course_helix", "course_diamond"}
    for s in COURSE:
        assert (s.motors, s.thrust_limits, s.termination.t_final) == ("ideal", "course", 30.0)
        assert (s.termination.pos_tol, s.termination.vel_tol) == (0.01, 0.01)
        assert conditions(s) == ["the thrust and the roll and pitch moments are limited through the rotors as "
                                 "the course's simulator limits them, and the yaw moment not at all: a yaw "
                                 "demand beyond the rotors' reach leaves the thrust as asked (on the real "
                                 "vehicle, and in the other scenarios, it drives two rotors to their top and "
                                 "two to their lowest)"]
    assert math.isclose(COURSE[0].vehicle_params().mass, 0.176)
