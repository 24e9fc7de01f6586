"""Why a flight fell, read from its record (grader.scoring.diagnosis), on flights of the real simulator.

Each cause is flown twice: once where it must be found, and once with the one change that
removes the cause (a moment scaled by I, a faster control rate, perfect motors), where the
same controller then flies and nothing may be reported. The sentences are checked for the
figures and the handout's terms a student acts on.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from grader.scoring.diagnosis import explain_flight, moment_reach, saturation_note
from reference import nanoplus, simulate

HOVER_AT = np.array([0.0, 0.0, 1.0])
OFFSET_START = {"pos": [0.3, -0.2, 0.73], "quat": [0.988771, 0.0, 0.0, 0.149438]}  # as scenarios/public/hover


def hover(t, qn):
    return {"pos": HOVER_AT, "vel": np.zeros(3), "acc": np.zeros(3), "yaw": 0.0, "yawdot": 0.0}


def pd(kp_att, kd_att, *, scaled_by_inertia=True):
    """The handout's linearised PD (equations 10, 14-17), written as a student writes it."""
    kp, kd = np.array([6.0, 6.0, 8.0]), np.array([4.0, 4.0, 5.0])
    kp_att, kd_att = np.asarray(kp_att, dtype=float), np.asarray(kd_att, dtype=float)

    def controller(qd, t, qn, params):
        q = qd[qn]
        acc = q["acc_des"] + kd * (q["vel_des"] - q["vel"]) + kp * (q["pos_des"] - q["pos"])
        g, yaw = params["gravity"], q["yaw_des"]
        phi = (acc[0] * math.sin(yaw) - acc[1] * math.cos(yaw)) / g
        theta = (acc[0] * math.cos(yaw) + acc[1] * math.sin(yaw)) / g
        e = np.array([phi, theta, yaw]) - q["euler"]
        wanted = kp_att * e + kd_att * (np.array([0.0, 0.0, q["yawdot_des"]]) - q["omega"])
        M = np.asarray(params["I"]) @ wanted if scaled_by_inertia else wanted
        return params["mass"] * (g + acc[2]), M

    return controller


def fly(controller, *, motors="ideal", rate=500.0, t_final=4.0):
    params = nanoplus()
    result = simulate(controller, hover, params, t_final=t_final, control_rate_hz=rate, motors=motors,
                      initial_state=OFFSET_START, fly_away_m=2.0, pos_tol=0.02, vel_tol=0.02, min_time=1.0)
    return result, explain_flight(result, params, motors)


def test_the_rotors_reach_is_equation_7_at_the_thrust_limits():
    p = nanoplus()
    span = (p.maxF - p.minF) / 4
    # roll: rotor 2 at its top, rotor 4 at its bottom; yaw: rotors 1, 3 up and 2, 4 down
    assert moment_reach(p) == pytest.approx([p.arm_length * span, p.arm_length * span, 2 * p.gamma * span])
    top, bottom = p.maxF / 4, p.minF / 4
    thrusts = np.array([top, bottom, top, bottom])
    assert (p.mixer @ thrusts)[3] == pytest.approx(moment_reach(p)[2])


def test_a_zero_thrust_is_named_with_the_weight():
    result, why = fly(lambda qd, t, qn, params: (0.0, [0.0, 0.0, 0.0]))
    assert result.exit_status == "fly_away"
    assert "the commanded thrust F was 0 N" in why[0] and "m g = 1.73 N" in why[0]


def test_a_moment_not_scaled_by_inertia_saturates_and_is_named():
    result, why = fly(pd([100, 100, 40], [10, 10, 8], scaled_by_inertia=False))
    assert result.exit_status in ("fly_away", "over_spin")
    # the root cause first: a rate loop alternating, or swings growing, follow from it
    sentence = why[0]
    assert sentence.startswith("the rotors were saturated")
    assert "not multiplied by the inertia I" in sentence and "equation 16" in sentence
    ratio = float(sentence.split("typically, for ")[1].split(" times")[0].replace(",", ""))
    assert ratio >= 10
    # the same gains through I fly the hover, and nothing is said of saturation
    scaled, none = fly(pd([100, 100, 40], [10, 10, 8]))
    assert scaled.exit_status == "complete" and none == [] and saturation_note(scaled, nanoplus()) == []


def test_a_rate_gain_too_high_for_the_rate_alternates_every_tick():
    # kd dt = 1500 / 500 = 3 > 2: the sampled rate loop is unstable; at 2000 Hz kd dt = 0.75
    stiff = pd([10000, 10000, 100], [1500, 1500, 20])
    result, why = fly(stiff)
    assert result.exit_status != "complete"
    chatter = next(s for s in why if "changed sign on" in s)
    assert "roll and pitch" in chatter and "500 times a second" in chatter and "2/dt = 1,000 1/s" in chatter
    # the same bound for a gain written without I: 2 Ixx / dt = 2 x 2.5e-4 x 500 = 0.25 N m s
    assert "kd above 2 I/dt: 0.250 N m s about b1" in chatter
    fast, none = fly(stiff, rate=2000.0)
    assert fast.exit_status == "complete" and none == []


def test_gains_tuned_for_perfect_motors_swing_further_each_time_with_the_lag():
    # attitude wn 60 rad/s, zeta 0.7: stable with perfect motors; behind the lag the loop
    # s^3 + km s^2 + km kd s + km kp is stable only for kp < km kd = 20 x 84 = 1680 < 3600
    tuned = pd([3600, 3600, 400], [84, 84, 40])
    result, why = fly(tuned, motors="first_order")
    assert result.exit_status in ("fly_away", "over_spin")
    swing = next(s for s in why if s.startswith("the attitude oscillated with a growing amplitude"))
    assert "motor lag of the handout's section 3.3" in swing and "perfect motors" in swing
    times = swing.split("further each swing")[0]
    assert times.count("° at t = ") >= 2
    ideal, none = fly(tuned, motors="ideal")
    assert ideal.exit_status == "complete" and none == []
