"""Hover: with exactly the hover thrust and no moment, the vehicle must not move.

Any error in gravity, thrust direction, mixing or rotor-speed conversion shows
up as an acceleration, and over a few seconds as drift.
"""
import numpy as np
import pytest

from reference import nanoplus, simulate

DURATION_S = 3.0


def hover_here(qd, t, qn, params):
    """Exact hover command: F = m g (N), M = 0 (N m)."""
    return params["mass"] * params["gravity"], [0.0, 0.0, 0.0]


def at(point):
    def trajectory(t, qn):
        return {"pos": list(point), "vel": [0, 0, 0], "acc": [0, 0, 0], "yaw": 0.0, "yawdot": 0.0}
    return trajectory


@pytest.mark.parametrize("motors", ["ideal", "first_order"])
def test_exact_hover_thrust_holds_still(motors):
    start = (0.3, -1.2, 2.0)
    # min_time beyond t_final: the run cannot "complete" early, every tick is flown.
    res = simulate(hover_here, at(start), nanoplus(), t_final=DURATION_S, motors=motors,
                   min_time=10.0)
    assert res.exit_status == "timeout"
    assert res.time[-1] == pytest.approx(DURATION_S)
    drift = np.abs(res.pos - np.array(start)).max()
    assert drift < 1e-9, f"hover drifted {drift:.3e} m"
    assert np.abs(res.vel).max() < 1e-9
    assert np.abs(res.omega).max() < 1e-12
    np.testing.assert_allclose(res.quat, np.tile([1.0, 0, 0, 0], (len(res.time), 1)), atol=1e-12)
    # The rotors report the hover speed, and their thrust is the weight.
    p = nanoplus()
    np.testing.assert_allclose(res.rotor_speeds, p.hover_rotor_speed, rtol=1e-12)
    np.testing.assert_allclose(res.thrust, p.mass * p.gravity, rtol=1e-12)


def test_a_little_more_thrust_climbs_as_newton_says():
    """The same test can fail: 1 % extra thrust must give z = 0.01 g t^2 / 2 exactly."""
    p = nanoplus()

    def climb(qd, t, qn, params):
        return 1.01 * params["mass"] * params["gravity"], [0.0, 0.0, 0.0]

    res = simulate(climb, at((0, 0, 0)), p, t_final=1.0, motors="ideal", min_time=10.0)
    expected = 0.5 * 0.01 * p.gravity * res.time ** 2
    np.testing.assert_allclose(res.pos[:, 2], expected, atol=1e-12)
    assert np.abs(res.pos[:, :2]).max() < 1e-12
