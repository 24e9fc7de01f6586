"""Free fall with every rotor at its minimum: z(t) = z0 - (g - minF/m) t^2 / 2.

A controller that asks for no thrust gets each rotor clamped to minF/4, so the
vehicle falls with constant acceleration g - minF/m. RK4 is exact on a
quadratic, so the match is to rounding.
"""
import numpy as np
import pytest

from reference import nanoplus, simulate


def no_thrust(qd, t, qn, params):
    return 0.0, [0.0, 0.0, 0.0]


def stay_at_origin(t, qn):
    return {"pos": [0, 0, 0], "vel": [0, 0, 0], "acc": [0, 0, 0], "yaw": 0.0, "yawdot": 0.0}


@pytest.mark.parametrize("motors", ["ideal", "first_order"])
def test_fall_with_rotors_at_minimum(motors):
    p = nanoplus()
    w_min = p.rotor_speed_min
    # First-order motors start at the minimum speed, so they stay there.
    res = simulate(no_thrust, stay_at_origin, p, t_final=1.5, motors=motors, min_time=10.0,
                   fly_away_m=1e6, max_speed=1e6,
                   initial_state={"rotor_speeds": [w_min] * 4})
    assert res.exit_status == "timeout"
    t = res.time
    a = p.gravity - p.minF / p.mass
    np.testing.assert_allclose(res.pos[:, 2], -0.5 * a * t ** 2, rtol=0, atol=1e-10)
    np.testing.assert_allclose(res.vel[:, 2], -a * t, rtol=0, atol=1e-10)
    assert np.abs(res.pos[:, :2]).max() < 1e-12
    np.testing.assert_allclose(res.rotor_speeds, w_min, rtol=1e-12)
    np.testing.assert_allclose(res.thrust, p.minF, rtol=1e-12)
    assert (res.saturated == 4).all()
    # Sanity of the reference value itself: minF is 5 % of the weight.
    assert a == pytest.approx(0.95 * p.gravity)


def test_starter_fall_with_rotors_spinning_down_from_hover():
    """The starter's fall: first-order rotors decay from hover speed to the minimum.

    w(t) = w_min + d exp(-km t), d = w_hover - w_min, and the thrust 4 kF w^2 has a
    closed-form double integral, so z(t) is known exactly.
    """
    p = nanoplus()
    res = simulate(no_thrust, stay_at_origin, p, t_final=1.5, min_time=10.0,
                   fly_away_m=1e6, max_speed=1e6)
    t, k = res.time, p.km
    w_min, d = p.rotor_speed_min, p.hover_rotor_speed - p.rotor_speed_min
    np.testing.assert_allclose(res.rotor_speeds[:, 0], w_min + d * np.exp(-k * t), rtol=5e-8)  # RK4 at km h = 0.04
    # Double integral over [0, t] of w(s)^2.
    w2_twice = (w_min ** 2 * t ** 2 / 2
                + 2 * w_min * d * (t / k - (1 - np.exp(-k * t)) / k ** 2)
                + d ** 2 * (t / (2 * k) - (1 - np.exp(-2 * k * t)) / (4 * k ** 2)))
    z = 4 * p.kF / p.mass * w2_twice - p.gravity * t ** 2 / 2
    np.testing.assert_allclose(res.pos[:, 2], z, rtol=0, atol=5e-8)  # of a 10 m fall
    # It falls more slowly than with rotors already at the minimum.
    a = p.gravity - p.minF / p.mass
    assert (res.pos[1:, 2] > -0.5 * a * t[1:] ** 2).all()
