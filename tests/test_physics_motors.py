"""Rotors: first-order lag, per-rotor limits, and the mixer of equation (7).

Handout, section 3: Fi = kF wi^2, Mi = kM wi^2, d(wi)/dt = km (wi_des - wi);
rotor 1 on +b1, 2 on +b2, 3 on -b1, 4 on -b2; rotors 1 and 3 spin about -b3,
so their reaction moment is +kM wi^2 about b3 (``reference.vehicle``).
"""
import math

import numpy as np
import pytest

from reference import nanoplus, simulate
from reference.dynamics import NanoplusDynamics
from reference.vehicle import rotor_thrusts_for


def stay(t, qn):
    return {"pos": [0, 0, 1], "vel": [0, 0, 0], "acc": [0, 0, 0], "yaw": 0.0, "yawdot": 0.0}


def constant(F, M):
    def controller(qd, t, qn, params):
        return F, list(M)
    return controller


FREE = dict(min_time=100.0, fly_away_m=1e9, max_speed=1e9, max_spin=1e9)


# ----- first-order lag ------------------------------------------------------
def test_rotor_step_response_is_first_order():
    """From the minimum speed, a step to w1 gives w(t) = w1 + (w_min - w1) exp(-km t)."""
    p = nanoplus()
    F = 1.3 * p.mass * p.gravity
    w_min, w1 = p.rotor_speed_min, math.sqrt(F / 4.0 / p.kF)
    res = simulate(constant(F, (0, 0, 0)), stay, p, t_final=0.5, motors="first_order",
                   initial_state={"rotor_speeds": [w_min] * 4}, **FREE)
    t = res.time
    expected = w1 + (w_min - w1) * np.exp(-p.km * t)
    assert len(t) == 251
    # RK4 with km h = 0.04 is accurate to ~1e-8 of the step; a wrong km or a
    # missing lag would be off by up to the whole step.
    err = np.abs(res.rotor_speeds - expected[:, None]).max() / (w1 - w_min)
    assert err < 1e-7
    np.testing.assert_allclose(res.rotor_speeds_commanded, w1, rtol=1e-12)
    # The recorded thrust is the one the spinning-up rotors make.
    np.testing.assert_allclose(res.thrust, 4 * p.kF * expected ** 2, rtol=1e-6)
    # At one time constant the rotor has covered 1 - 1/e of the step.
    i = int(round(1.0 / p.km * 500))
    assert (res.rotor_speeds[i, 0] - w_min) / (w1 - w_min) == pytest.approx(1 - math.exp(-1), abs=1e-7)


def test_ideal_motors_have_no_lag():
    p = nanoplus()
    F = 1.3 * p.mass * p.gravity
    res = simulate(constant(F, (0, 0, 0)), stay, p, t_final=0.1, motors="ideal",
                   initial_state={"rotor_speeds": [p.rotor_speed_min] * 4}, **FREE)
    np.testing.assert_allclose(res.rotor_speeds, math.sqrt(F / 4 / p.kF), rtol=1e-12)
    np.testing.assert_allclose(res.thrust, F, rtol=1e-12)


# ----- saturation ------------------------------------------------------------
def expected_applied(p, F, M):
    """Thrust (N), moment (N m) and clamped-rotor count from each rotor clamped to [minF/4, maxF/4]."""
    f = rotor_thrusts_for(p, F, M)
    clamped = np.clip(f, p.minF / 4, p.maxF / 4)
    u = p.mixer @ clamped
    return u[0], u[1:], int(np.sum(clamped != f))


SATURATING = {
    "beyond maxF": (10.0, (0, 0, 0)),
    "negative thrust": (-3.0, (0, 0, 0)),
    "huge yaw moment": (1.7266, (0, 0, 5.0)),
    "huge roll moment": (1.7266, (0.4, 0, 0)),
    "absurd": (1e300, (-1e300, 3e299, 1e301)),
}


@pytest.mark.parametrize("name", sorted(SATURATING))
def test_saturation_clamps_each_rotor_and_reports_it(name):
    p = nanoplus()
    F, M = SATURATING[name]
    res = simulate(constant(F, M), stay, p, t_final=0.05, motors="ideal", **FREE)
    Fa, Ma, n_sat = expected_applied(p, F, M)
    assert n_sat > 0
    np.testing.assert_allclose(res.thrust, Fa, rtol=1e-12)
    np.testing.assert_allclose(res.moment, np.tile(Ma, (len(res.time), 1)), rtol=1e-9, atol=1e-15)
    assert (res.saturated == n_sat).all()
    np.testing.assert_allclose(res.commanded_thrust, F)
    speeds = res.rotor_speeds
    assert speeds.min() >= p.rotor_speed_min * (1 - 1e-12)
    assert speeds.max() <= p.rotor_speed_max * (1 + 1e-12)


def test_saturated_yaw_moment_is_the_most_the_rotors_can_make():
    p = nanoplus()
    res = simulate(constant(p.weight, (0, 0, 5.0)), stay, p, t_final=0.02, motors="ideal", **FREE)
    # Rotors 1 and 3 at maxF/4, 2 and 4 at minF/4.
    np.testing.assert_allclose(res.rotor_speeds[0], [p.rotor_speed_max, p.rotor_speed_min] * 2, rtol=1e-12)
    assert res.moment[0, 2] == pytest.approx(2 * p.gamma * (p.maxF - p.minF) / 4, rel=1e-12)
    assert res.thrust[0] == pytest.approx((p.maxF + p.minF) / 2, rel=1e-12)


def test_thrust_follows_the_command_change_at_the_same_tick():
    """With ideal motors the thrust recorded at a tick is the one commanded at that tick."""
    p = nanoplus()

    def steps(qd, t, qn, params):
        return (10.0 if t >= 0.01 - 1e-12 else -1.0), [0.0, 0.0, 0.0]

    res = simulate(steps, stay, p, t_final=0.02, motors="ideal", **FREE)
    expected = np.where(res.time >= 0.01 - 1e-12, p.maxF, p.minF)
    np.testing.assert_allclose(res.thrust, expected, rtol=1e-12)


def test_first_order_rotors_never_leave_their_limits():
    p = nanoplus()

    def bang_bang(qd, t, qn, params):
        return (10.0 if int(t * 20) % 2 else -1.0), [0.0, 0.0, 0.3 * math.sin(30 * t)]

    res = simulate(bang_bang, stay, p, t_final=1.0, **FREE)
    assert res.rotor_speeds.min() >= p.rotor_speed_min * (1 - 1e-12)
    assert res.rotor_speeds.max() <= p.rotor_speed_max * (1 + 1e-12)
    assert res.rotor_speeds.max() > 0.9 * p.rotor_speed_max  # the limits were approached
    assert (res.saturated > 0).all()


def test_rotor_limits_are_the_handouts():
    p = nanoplus()
    assert p.minF == pytest.approx(0.05 * p.mass * p.gravity)
    assert p.maxF == pytest.approx(2.5 * p.mass * p.gravity)
    assert p.kF * p.rotor_speed_min ** 2 == pytest.approx(p.minF / 4)
    assert p.kF * p.rotor_speed_max ** 2 == pytest.approx(p.maxF / 4)
    assert 590 < p.rotor_speed_min < 600 and 4190 < p.rotor_speed_max < 4210


# ----- mixer -------------------------------------------------------------------
ROTOR_POSITIONS = np.array([[1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]], dtype=float)
# Rotors 1 and 3 spin about -b3; the reaction on the frame is along +b3.
REACTION_SIGN = np.array([+1, -1, +1, -1], dtype=float)


def test_mixer_is_equation_7_from_the_geometry():
    """Each rotor's thrust Fi b3 at ri gives the moment ri x Fi b3 plus its reaction +-gamma Fi b3."""
    p = nanoplus()
    columns = []
    for r, sign in zip(p.arm_length * ROTOR_POSITIONS, REACTION_SIGN):
        moment = np.cross(r, [0, 0, 1.0]) + sign * p.gamma * np.array([0, 0, 1.0])
        columns.append([1.0, *moment])
    np.testing.assert_allclose(p.mixer, np.array(columns).T, rtol=0, atol=1e-15)
    assert p.gamma == pytest.approx(p.kM / p.kF)


def test_dynamics_wrench_and_command_agree_with_the_mixer():
    p = nanoplus()
    dyn = NanoplusDynamics(p)
    rng = np.random.default_rng(3)
    for _ in range(20):
        f = rng.uniform(p.minF / 4 * 1.1, p.maxF / 4 * 0.9, size=4)
        u = p.mixer @ f
        speeds, n_sat = dyn.rotor_command(u[0], u[1:])
        assert n_sat == 0
        np.testing.assert_allclose(p.kF * np.square(speeds), f, rtol=1e-12)
        F, M = dyn.wrench(speeds)
        np.testing.assert_allclose([F, *M], u, rtol=1e-10, atol=1e-14)


def test_speeding_up_rotors_1_and_3_yaws_positively():
    """Reaction torque of rotors spinning about -b3 is +b3: more speed on 1 and 3 gives r-dot > 0."""
    p = nanoplus()
    dyn = NanoplusDynamics(p, "ideal")
    w = p.hover_rotor_speed
    s = [0.0] * 6 + [1.0, 0.0, 0.0, 0.0] + [0.0] * 3 + [1.1 * w, w, 1.1 * w, w]
    d = dyn.derivative(s, s[13:])
    F, M = dyn.wrench(s[13:])
    assert M[2] > 0 and M[0] == 0 and M[1] == 0
    np.testing.assert_allclose(d[10:13], p.invI @ np.array(M), rtol=1e-12)
    assert d[12] > 0
    # And rotor 2 alone faster (on +b2) rolls positively about b1, rotor 3 (on -b1) pitches positively.
    F, M = dyn.wrench([w, 1.1 * w, w, w])
    assert M[0] > 0 and M[2] < 0
    F, M = dyn.wrench([w, w, 1.1 * w, w])
    assert M[1] > 0 and M[2] > 0
