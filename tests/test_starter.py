"""The starter submission: zero commands make the quadrotor fall from (0, 0, 0) as physics says.

With F = 0 and M = 0 commanded, every rotor is clamped to its minimum thrust
minF/4; its speed decays from hover, w0, towards the minimum, wm, as
w(t) = wm + (w0 - wm) e^(-km t), so the thrust is 4 kF w(t)^2 and
    z''(t) = 4 kF w(t)^2 / m - g,
which integrates in closed form (below). Late in the fall that is the
min-thrust free fall, -1/2 (g - minF/m) t^2, shifted by the rotors' spin-down.
"""
from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from reference import nanoplus, simulate, trajectories

STARTER = Path(__file__).resolve().parents[1] / "submissions" / "starter"


def load(module: str):
    spec = importlib.util.spec_from_file_location(f"starter_{module}", STARTER / f"{module}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return getattr(mod, module)


controller, circle, diamond = load("controller"), load("circle"), load("diamond")


def fall_with_lag(t, p):
    """Height z (m) and vertical velocity (m/s) at t (s) of the lagged min-thrust fall from rest at z = 0."""
    k, wm = p.km, p.rotor_speed_min
    d = p.hover_rotor_speed - wm
    c = 4.0 * p.kF / p.mass
    e1, e2 = np.exp(-k * t), np.exp(-2.0 * k * t)
    v = c * (wm * wm * t + 2 * wm * d * (1 - e1) / k + d * d * (1 - e2) / (2 * k)) - p.gravity * t
    z = c * (wm * wm * t * t / 2 + 2 * wm * d * (t / k - (1 - e1) / k ** 2)
             + d * d * (t / (2 * k) - (1 - e2) / (4 * k * k))) - p.gravity * t * t / 2
    return z, v


def test_the_closed_form_agrees_with_a_direct_integration():
    # guards the formula itself: the same ODE integrated numerically to 1e-12
    p = nanoplus()

    def rhs(t, y):
        z, v, w = y
        return [v, 4 * p.kF * w * w / p.mass - p.gravity, p.km * (p.rotor_speed_min - w)]

    times = np.linspace(0, 1.2, 61)
    sol = solve_ivp(rhs, (0, 1.2), [0, 0, p.hover_rotor_speed], t_eval=times, rtol=1e-12, atol=1e-12,
                    method="DOP853")
    z, v = fall_with_lag(times, p)
    np.testing.assert_allclose(sol.y[0], z, atol=1e-9)
    np.testing.assert_allclose(sol.y[1], v, atol=1e-9)


def test_starter_falls_from_the_origin_as_the_lagged_rotors_allow():
    p = nanoplus()
    line = trajectories.make("line", start=[0, 0, 0], end=[1, 0, 0])
    r = simulate(controller, line, p, t_final=5.0)
    assert r.exit_status == "fly_away"
    assert "fell" in r.message
    np.testing.assert_array_equal(r.pos[0], [0, 0, 0])
    z, v = fall_with_lag(r.time, p)
    np.testing.assert_allclose(r.pos[:, 2], z, atol=1e-8)
    np.testing.assert_allclose(r.vel[:, 2], v, atol=1e-8)
    # straight down, without tilting: all four rotors are alike, so no moment
    assert np.all(r.pos[:, :2] == 0) and np.all(r.quat[:, 1:] == 0)
    # rotors spin down towards the minimum with the motor's time constant
    w = p.rotor_speed_min + (p.hover_rotor_speed - p.rotor_speed_min) * np.exp(-p.km * r.time)
    # (to RK4's truncation at 2 ms steps: (km h)^5 / 120 ~ 1e-9 of the gap per step)
    np.testing.assert_allclose(r.rotor_speeds[:, 0], w, rtol=1e-7)
    # late in the fall it drops at the min-thrust rate g - minF/m
    accel = np.gradient(r.vel[:, 2], r.time)
    assert accel[-5] == pytest.approx(-(p.gravity - p.minF / p.mass), rel=1e-3)
    # and the run ends at the first tick more than 5 m from the desired position
    away = np.hypot(z - np.array([line(t)["pos"][2] for t in r.time]),
                    np.array([line(t)["pos"][0] for t in r.time]))
    assert r.time[-1] == r.time[np.argmax(away > 5.0)]


def test_with_ideal_motors_the_fall_is_the_min_thrust_parabola():
    p = nanoplus()
    r = simulate(controller, circle, p, t_final=5.0, motors="ideal", min_time=3.0)
    assert r.exit_status == "fly_away" and "fell" in r.message
    np.testing.assert_allclose(r.pos[:, 2], -0.5 * (p.gravity - p.minF / p.mass) * r.time ** 2, atol=1e-10)


@pytest.mark.parametrize("traj", [circle, diamond])
def test_starter_trajectories_are_the_constant_origin(traj):
    for t in (0.0, 1.0, 7.5, math.inf):
        d = traj(t, 0)
        for key in ("pos", "vel", "acc"):
            assert np.shape(d[key]) == (3,) and not np.any(d[key])
        assert d["yaw"] == 0.0 and d["yawdot"] == 0.0


def test_starter_controller_commands_nothing():
    F, M, trpy, drpy = controller([{}], 0.0, 0, {})
    assert F == 0 and np.shape(M) == (3,) and not np.any(M)
    assert np.shape(trpy) == (4,) and np.shape(drpy) == (3,)
