"""Verdicts, points and reasons from flights, faults and spec checks."""
from __future__ import annotations

import numpy as np
import pytest

from grader.scenarios import load_scenario
from grader.scoring.metrics import METRIC_NAMES
from grader.scoring.score import score_scenario, total
from grader.scoring.spec import Check
from grader.verdicts import VERDICTS

from test_scoring_metrics import make_result

SCENARIO = """name: scored
visibility: public
trajectory: {source: student, module: circle}
scoring:
  points: 30
  max_completion_time_s: 16
  max_rms_error_m: 0.10
  max_path_error_m: 0.08
  time_credit: {share: 0.3, full_at_s: 10, zero_at_s: 16}
  error_credit: {share: 0.2, full_at_m: 0.02, zero_at_m: 0.10}
"""
KEYS = {"verdict", "passed", "points", "max_points", "reasons", "message", "diagnosis", "checks", "metrics",
        "thresholds"}


@pytest.fixture
def scenario(tmp_path):
    p = tmp_path / "scored.yaml"
    p.write_text(SCENARIO)
    return load_scenario(p)


def flight(status="complete", message="reached the stop and came to rest at t = 9.000 s", completion=9.0):
    t = np.arange(5) * 0.01
    pos = np.zeros((5, 3))
    r = make_result(t, pos, pos, status=status, completion=completion if status == "complete" else None)
    r.message = message
    return r


def metrics(**values):
    m = {name: None for name in METRIC_NAMES}
    m.update(completion_time_s=9.0, rms_error_m=0.01, max_error_m=0.02, path_error_m=0.01, final_error_m=0.004)
    m.update(values)
    return m


def test_a_good_fast_accurate_flight_gets_every_point(scenario):
    e = score_scenario(scenario, fault=None, result=flight(), metrics=metrics(), checks=[Check("radius", True, "ok")])
    assert set(e) == KEYS
    assert (e["verdict"], e["passed"], e["points"], e["max_points"], e["reasons"]) == ("ok", True, 30.0, 30.0, [])
    assert e["checks"] == [{"name": "radius", "passed": True, "detail": "ok"}]
    assert e["thresholds"] == {"max_completion_time_s": 16.0, "max_rms_error_m": 0.10, "max_path_error_m": 0.08}
    assert e["message"].startswith("reached the stop")


def test_speed_credit_is_linear_between_full_and_zero(scenario):
    e = score_scenario(scenario, fault=None, result=flight(completion=13.0),
                       metrics=metrics(completion_time_s=13.0), checks=[])
    # half of the 30 % share for speed is lost: 0.5 * 0.3 * 30 = 4.5 points
    assert e["verdict"] == "ok" and e["points"] == pytest.approx(25.5)
    assert len(e["reasons"]) == 1 and "13.00 s" in e["reasons"][0] and "4.5 point(s) lost" in e["reasons"][0]


def test_accuracy_credit_and_speed_credit_add_up(scenario):
    e = score_scenario(scenario, fault=None, result=flight(completion=16.0),
                       metrics=metrics(completion_time_s=16.0, rms_error_m=0.06), checks=[])
    # speed: all 9 points of its share lost; accuracy: half of 6 points lost
    assert e["points"] == pytest.approx(30 - 9 - 3)
    assert len(e["reasons"]) == 2 and "RMS error 0.060 m" in e["reasons"][1]


def test_each_missed_threshold_has_its_sentence(scenario):
    e = score_scenario(scenario, fault=None, result=flight(),
                       metrics=metrics(rms_error_m=0.12, path_error_m=0.09), checks=[])
    assert (e["verdict"], e["passed"], e["points"]) == ("threshold_missed", False, 0.0)
    assert e["reasons"] == ["RMS error 0.120 m is above the threshold 0.100 m",
                            "Path error 0.090 m is above the threshold 0.080 m"]


def test_a_failed_spec_check_wins_over_a_good_flight(scenario):
    checks = [Check("radius", False, "radius 4.50 m at t = 1.00 s, expected 5 m"),
              Check("counter_clockwise", False, "the helix turns clockwise"), Check("start", True, "fine")]
    e = score_scenario(scenario, fault=None, result=flight(), metrics=metrics(), checks=checks)
    assert (e["verdict"], e["points"]) == ("spec_failed", 0.0)
    assert e["reasons"] == ["trajectory spec: radius 4.50 m at t = 1.00 s, expected 5 m",
                            "trajectory spec: the helix turns clockwise"]
    assert len(e["checks"]) == 3


def test_a_crash_outranks_a_failed_spec_check_and_lists_it(scenario):
    fell = "the quadrotor fell: 2.01 m below its desired position at t = 0.688 s"
    checks = [Check("start", False, "starts at (0, 0, 0), expected (5, 0, 0) (5.000 m away)")]
    e = score_scenario(scenario, fault=None, result=flight("fly_away", fell), metrics=metrics(), checks=checks)
    assert (e["verdict"], e["points"]) == ("fly_away", 0.0)
    assert e["reasons"] == [fell, "trajectory spec: starts at (0, 0, 0), expected (5, 0, 0) (5.000 m away)"]


def test_a_failed_spec_check_outranks_a_timeout(scenario):
    checks = [Check("ends_at_rest", False, "does not come to rest by t = 20.00 s")]
    e = score_scenario(scenario, fault=None, result=flight("timeout", "did not come to rest"),
                       metrics=metrics(completion_time_s=None), checks=checks)
    assert e["verdict"] == "spec_failed" and e["reasons"] == ["trajectory spec: does not come to rest by t = 20.00 s"]


ACC_WRONG = Check("acc_consistent", False, "acc is not the derivative of vel in 786 of 2000 sample intervals, "
                                          "first between t = 0.01 s and t = 0.02 s")
VEL_WRONG = Check("vel_consistent", False, "vel is not the derivative of pos in 99 of 2000 sample intervals, "
                                          "first between t = 13.00 s and t = 13.01 s")


def test_wrong_derivatives_cost_their_share_of_a_passing_flight(scenario):
    e = score_scenario(scenario, fault=None, result=flight(), metrics=metrics(), checks=[ACC_WRONG])
    # flown and scored: 30 points, less the default 25 % share for the derivatives
    assert (e["verdict"], e["passed"], e["points"]) == ("ok", True, 22.5)
    [reason] = e["reasons"]
    assert "786 of 2000" in reason and "t = 0.01 s" in reason and "sampled every 0.01 s" in reason
    assert "7.5 point(s) lost" in reason and "make acc the time derivative of vel" in reason
    both = score_scenario(scenario, fault=None, result=flight(completion=13.0),
                          metrics=metrics(completion_time_s=13.0), checks=[VEL_WRONG, ACC_WRONG])
    # the penalty is taken once, after the speed credit (4.5 points)
    assert both["points"] == pytest.approx(30 - 4.5 - 7.5) and len(both["reasons"]) == 2
    assert "make vel the time derivative of pos" in both["reasons"][1] and "99 of 2000" in both["reasons"][1]


def test_wrong_derivatives_with_a_geometry_failure_are_still_spec_failed(scenario):
    checks = [Check("radius", False, "radius 4.50 m at t = 1.00 s, expected 5 m"), ACC_WRONG]
    e = score_scenario(scenario, fault=None, result=flight(), metrics=metrics(), checks=checks)
    assert (e["verdict"], e["points"]) == ("spec_failed", 0.0)
    assert e["reasons"][0] == "trajectory spec: radius 4.50 m at t = 1.00 s, expected 5 m"
    assert "786 of 2000" in e["reasons"][1]


def test_a_scenario_can_make_wrong_derivatives_a_failure(tmp_path):
    p = tmp_path / "strict.yaml"
    p.write_text(SCENARIO + "  derivatives: {on_failure: fail}\n")
    e = score_scenario(load_scenario(p), fault=None, result=flight(), metrics=metrics(), checks=[ACC_WRONG])
    assert (e["verdict"], e["points"]) == ("spec_failed", 0.0)
    assert e["reasons"] == ["trajectory spec: " + ACC_WRONG.detail]
    p.write_text(SCENARIO + "  derivatives: {share: 0.5}\n")
    half = score_scenario(load_scenario(p), fault=None, result=flight(), metrics=metrics(), checks=[ACC_WRONG])
    assert (half["verdict"], half["points"]) == ("ok", 15.0)


def test_a_timeout_with_wrong_derivatives_is_a_timeout(scenario):
    e = score_scenario(scenario, fault=None, result=flight("timeout", "did not come to rest"),
                       metrics=metrics(completion_time_s=None), checks=[ACC_WRONG])
    assert (e["verdict"], e["points"]) == ("timeout", 0.0)
    assert e["reasons"][0] == "did not come to rest" and "786 of 2000" in e["reasons"][1]


def test_a_crash_lists_its_diagnosis_after_its_sentence(scenario):
    fell = "the quadrotor fell: 2.01 m below its desired position at t = 0.688 s"
    why = ["the rotors were saturated (one or more at a limit) on 100% of the control ticks"]
    e = score_scenario(scenario, fault=None, result=flight("fly_away", fell), metrics=metrics(), checks=[],
                       diagnosis=why)
    assert e["reasons"] == [fell] + why and e["diagnosis"] == why
    calm = score_scenario(scenario, fault=None, result=flight(), metrics=metrics(), checks=[], diagnosis=why)
    assert calm["verdict"] == "ok" and calm["reasons"] == [] and calm["diagnosis"] == why


@pytest.mark.parametrize("status", ["timeout", "fly_away", "over_speed", "over_spin", "diverged"])
def test_a_flight_that_did_not_complete_gets_its_status(scenario, status):
    msg = "the quadrotor fell: 2.01 m below its desired position at t = 0.688 s"
    e = score_scenario(scenario, fault=None, result=flight(status, msg), metrics=metrics(completion_time_s=None),
                       checks=[])
    assert (e["verdict"], e["points"], e["reasons"], e["message"]) == (status, 0.0, [msg], msg)


def test_a_student_fault_gets_its_verdict_and_no_points(scenario):
    sentence = "controller raised ZeroDivisionError: division by zero at t = 0.002 s"
    e = score_scenario(scenario, fault=("runtime_error", sentence), result=None, metrics=None, checks=[])
    assert (e["verdict"], e["passed"], e["points"], e["reasons"]) == ("runtime_error", False, 0.0, [sentence])
    assert e["metrics"] == {name: None for name in METRIC_NAMES}


def test_a_fault_recorded_in_the_flight_itself(scenario):
    e = score_scenario(scenario, fault=None, result=flight("nan_command", "controller thrust F contains nan"),
                       metrics=metrics(completion_time_s=None), checks=[])
    assert (e["verdict"], e["points"]) == ("nan_command", 0.0)


def test_ungradable_is_never_a_zero(scenario):
    e = score_scenario(scenario, fault=("ungradable", "the sandbox could not start: no bwrap"), result=None,
                       metrics=None, checks=[])
    assert e["verdict"] == "ungradable" and e["points"] is None and e["max_points"] == 30.0
    assert "not the student's fault" in e["reasons"][0] and "no bwrap" in e["reasons"][0]


def test_every_verdict_given_is_in_the_vocabulary(scenario):
    cases = [dict(fault=None, result=flight(), metrics=metrics(), checks=[]),
             dict(fault=None, result=flight(), metrics=metrics(rms_error_m=1.0), checks=[]),
             dict(fault=None, result=flight(), metrics=metrics(), checks=[Check("x", False, "bad")]),
             dict(fault=("ungradable", "x"), result=None, metrics=None, checks=[])]
    for kw in cases:
        assert score_scenario(scenario, **kw)["verdict"] in VERDICTS


def test_a_threshold_on_a_metric_that_was_not_measured_is_missed(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text("name: s\nvisibility: public\ntrajectory: {source: reference, name: hover}\n"
                 "scoring: {max_final_error_m: 0.01}\n")
    e = score_scenario(load_scenario(p), fault=None, result=flight(), metrics=metrics(final_error_m=None), checks=[])
    assert e["verdict"] == "threshold_missed" and "could not be measured" in e["reasons"][0]


def test_total_leaves_ungradable_scenarios_out():
    entries = [{"points": 30.0, "max_points": 30.0, "passed": True},
               {"points": 0.0, "max_points": 10.0, "passed": False},
               {"points": None, "max_points": 10.0, "passed": False}]
    assert total(entries) == (30.0, 40.0, False)
    assert total(entries[:1]) == (30.0, 30.0, True)
    assert total([]) == (0.0, 0.0, False)
