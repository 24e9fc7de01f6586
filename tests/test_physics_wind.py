"""Wind, drag, turbulence and gusts against closed forms, statistics and convergence order.

The drag law is F = -c |v - w| (v - w) (reference.wind). With the thrust exactly
cancelling gravity and no moment, the horizontal motion is drag alone, which has
a closed form; falling with the rotors at their minimum reaches the terminal
velocity sqrt((m g - minF) / c) along a tanh. A vehicle held still in a steady
wind must lean into it by atan(c W^2 / (m g)), whatever controller holds it.
"""
import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from reference import nanoplus, simulate
from reference.dynamics import NanoplusDynamics
from reference.plant import DisturbedPlant
from reference.rotations import euler_to_quat
from reference.wind import COMPONENTS, DEFAULT_DRAG_COEFFICIENT, F_MAX, Gust, Turbulence, Wind
from reference.world import World

ROOT = Path(__file__).resolve().parents[1]
FREE = dict(min_time=1e9, fly_away_m=1e9, max_speed=1e9, max_spin=1e9)


def stay(t, qn):
    return {"pos": [0, 0, 1], "vel": [0, 0, 0], "acc": [0, 0, 0], "yaw": 0.0, "yawdot": 0.0}


def hover_thrust(qd, t, qn, params):
    return params.mass * params.gravity, [0.0, 0.0, 0.0]


def minimum_thrust(qd, t, qn, params):
    return 0.0, [0.0, 0.0, 0.0]  # clamped up to minF


@pytest.mark.parametrize("wind_x, v0", [(4.0, 0.0), (-2.5, 0.0), (0.0, 3.0), (1.5, -2.0)])
def test_horizontal_drag_matches_the_closed_form(wind_x, v0):
    """m du/dt = -c |u| u for u = v - w: u(t) = u0 / (1 + c |u0| t / m)."""
    p, c = nanoplus(), 0.02
    res = simulate(hover_thrust, stay, p, t_final=3.0, motors="ideal", initial_state={"vel": [v0, 0, 0]},
                   world=World(wind=Wind((wind_x, 0.0, 0.0), c)), **FREE)
    u0 = v0 - wind_x
    expected = wind_x + u0 / (1.0 + c * abs(u0) * res.time / p.mass)
    np.testing.assert_allclose(res.vel[:, 0], expected, rtol=0, atol=1e-10 * max(abs(u0), 1.0))
    # no force across the wind, and the attitude untouched (the drag acts at the centre of mass)
    assert np.abs(res.vel[:, 1:]).max() < 1e-9 and np.abs(res.omega).max() < 1e-9
    # the position is the integral of that velocity: x(t) = w t + (m / c) sign(u0) ln(1 + c |u0| t / m)
    if u0 != 0:
        x = wind_x * res.time + p.mass / c * math.copysign(1.0, u0) * np.log1p(c * abs(u0) * res.time / p.mass)
        np.testing.assert_allclose(res.pos[:, 0], x, atol=1e-9)


def test_falling_reaches_the_terminal_velocity_along_a_tanh():
    p, c = nanoplus(), DEFAULT_DRAG_COEFFICIENT
    res = simulate(minimum_thrust, stay, p, t_final=20.0, motors="ideal", world=World(wind=Wind()), **FREE)
    a = p.gravity - p.minF / p.mass           # m/s^2 downward without drag
    v_terminal = math.sqrt(a * p.mass / c)    # where c v^2 = m g - minF
    expected = -v_terminal * np.tanh(res.time * math.sqrt(a * c / p.mass))
    np.testing.assert_allclose(res.vel[:, 2], expected, atol=1e-8 * v_terminal)
    assert res.vel[-1, 2] == pytest.approx(-v_terminal, rel=1e-3)  # 20 s is several time constants
    assert 20.0 < v_terminal < 25.0  # the Nano+'s, at the default drag coefficient


def _textbook_controller():
    spec = importlib.util.spec_from_file_location("textbook_pd", ROOT / "tests/fixtures/handout_pd/textbook.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.controller


@pytest.mark.parametrize("wind", [(5.0, 0.0, 0.0), (-3.0, 4.0, 0.0)])
def test_a_vehicle_held_in_a_steady_wind_leans_by_the_analytic_angle(wind):
    """At rest in wind w: thrust T b3 = m g e3 - F_drag(-w), so tilt = atan(c W^2 / m g), T = |m g e3 + c W w|."""
    p, c = nanoplus(), 0.01
    res = simulate(_textbook_controller(), stay, p, t_final=15.0, motors="ideal",
                   world=World(wind=Wind(wind, c)), **FREE)
    W = math.sqrt(sum(x * x for x in wind))
    drag_at_rest = c * W * np.array(wind)    # the air pushes downwind on a vehicle at rest
    needed = np.array([0.0, 0.0, p.weight]) - drag_at_rest
    tilt_expected = math.atan2(c * W * W, p.weight)
    # How far from rest the flight still is bounds the difference: m |a| + the drag change from v.
    v_end = res.vel[-1]
    a_end = (res.vel[-1] - res.vel[-2]) * res.control_rate_hz
    slack = p.mass * np.linalg.norm(a_end) + c * (2 * W * np.linalg.norm(v_end) + v_end @ v_end) + 1e-9
    b3 = np.array([2 * (res.quat[-1, 1] * res.quat[-1, 3] + res.quat[-1, 0] * res.quat[-1, 2]),
                   2 * (res.quat[-1, 2] * res.quat[-1, 3] - res.quat[-1, 0] * res.quat[-1, 1]),
                   1 - 2 * (res.quat[-1, 1] ** 2 + res.quat[-1, 2] ** 2)])
    thrust_vector = res.thrust[-1] * b3
    assert np.linalg.norm(thrust_vector - needed) <= slack
    tilt = math.acos(b3[2])
    assert abs(tilt - tilt_expected) <= slack / np.linalg.norm(needed)
    assert tilt_expected > math.radians(2.0)  # large enough to be told apart from level
    # and it leans into the wind: the thrust's horizontal part points upwind
    assert thrust_vector[:2] @ np.array(wind[:2]) < 0


# ----- turbulence ---------------------------------------------------------------
def _sampled(turb: Turbulence, t: np.ndarray) -> np.ndarray:
    """The turbulence at many times (N, 3), from its components; checked against velocity() on some of them."""
    u = np.stack([np.sin(np.outer(t, [w for _, w, _ in axis]) + [ph for _, _, ph in axis]) @ [a for a, _, _ in axis]
                  for axis in turb.components], axis=1)
    for i in range(0, len(t), max(1, len(t) // 50)):
        np.testing.assert_allclose(turb.velocity(float(t[i])), u[i], rtol=0, atol=1e-12)
    return u


def test_turbulence_has_the_standard_deviation_it_was_given():
    """The mean of u^2 over K samples dt apart differs from sum(a^2) / 2 = sigma^2 only by the
    oscillating terms of u^2; a sum of K cosines of step theta is at most 1 / |sin(theta / 2)|, so the
    difference is bounded by sum_i a_i^2 / (2 K |sin(w_i dt)|)
    + sum_{i<j} a_i a_j (1 / (K |sin((w_i - w_j) dt / 2)|) + 1 / (K |sin((w_i + w_j) dt / 2)|))."""
    sigma, dt, K = 0.7, 0.04, 500_000
    turb = Turbulence(sigma, 1.0, 7)
    u = _sampled(turb, np.arange(K) * dt)
    for axis, components in enumerate(turb.components):
        a = np.array([c[0] for c in components])
        w = np.array([c[1] for c in components])
        bound = float(np.sum(a ** 2 / (2 * K * np.abs(np.sin(w * dt)))))
        for i in range(len(a)):
            for j in range(i + 1, len(a)):
                bound += a[i] * a[j] / K * (1 / abs(math.sin((w[i] - w[j]) * dt / 2))
                                            + 1 / abs(math.sin((w[i] + w[j]) * dt / 2)))
        assert abs(np.mean(u[:, axis] ** 2) - sigma ** 2) <= bound, (axis, np.mean(u[:, axis] ** 2), bound)
        assert bound < 0.05 * sigma ** 2, bound  # tight enough to tell a wrong sigma from the right one
        # and no mean wind of its own: the mean of the samples is within sum_i a_i / (K |sin(w_i dt / 2)|)
        assert abs(np.mean(u[:, axis])) <= float(np.sum(a / (K * np.abs(np.sin(w * dt / 2)))))


@pytest.mark.parametrize("tau", [0.4, 1.5, 6.0])
def test_turbulence_is_coloured_like_the_dryden_spectrum(tau):
    """The time-averaged autocorrelation of the sinusoids, sum a^2/2 cos(w lag) / sigma^2, estimates
    exp(-lag / tau) (the Dryden spectrum's, cut at F_MAX) from 3 x COMPONENTS stratified draws: it must lie
    within 5 standard deviations of that estimator, computed from the strata, of its expectation."""
    sigma = 1.0
    turb = Turbulence(sigma, tau, 3)
    top = math.atan(2 * math.pi * F_MAX * tau)
    n = COMPONENTS
    for lag in (0.25 * tau, 0.5 * tau, tau, 2 * tau):
        def c(q):
            return math.cos(lag * math.tan(q * top) / tau)  # cos(2 pi f lag) at the spectrum's share q
        means, variances = [], []
        for k in range(n):
            lo, hi = k / n, (k + 1) / n
            m1 = quad(c, lo, hi, limit=200)[0] * n
            m2 = quad(lambda q: c(q) ** 2, lo, hi, limit=200)[0] * n
            means.append(m1)
            variances.append(max(0.0, m2 - m1 * m1))
        expected = float(np.mean(means))
        sd = math.sqrt(3 * sum(variances)) / (3 * n)
        r = sum(a * a / 2 * math.cos(w * lag) for axis in turb.components for a, w, _ in axis) / 3 / sigma ** 2
        assert abs(r - expected) <= 5 * sd + 1e-12, (lag, r, expected, sd)
        assert abs(expected - math.exp(-lag / tau)) < 0.03  # cutting at 10 Hz changes the colour little
        assert sd < 0.05  # so a white or wrongly coloured spectrum would be caught


def test_the_same_seed_gives_the_same_air_and_another_seed_other_air():
    a, b, c = Turbulence(0.5, 1.0, 11), Turbulence(0.5, 1.0, 11), Turbulence(0.5, 1.0, 12)
    times = [0.0, 0.37, 5.5, 123.4]
    assert [a.velocity(t) for t in times] == [b.velocity(t) for t in times]
    assert a.velocity(5.5) != c.velocity(5.5)


# ----- gust ------------------------------------------------------------------------
def test_a_gust_gives_its_impulse():
    """Drag off, thrust = weight: the velocity change is the gust's impulse over m (F_peak T / 2 / m)."""
    p = nanoplus()
    gust = Gust(0.5, 0.3, (0.2, -0.1, 0.05))
    res = simulate(hover_thrust, stay, p, t_final=1.5, motors="ideal",
                   world=World(wind=Wind(drag_coefficient=0.0, gust=gust)), **FREE)
    before, after = res.time < 0.5, res.time > 0.8
    assert np.abs(res.vel[before]).max() < 1e-12
    np.testing.assert_allclose(res.vel[after], np.tile(np.array(gust.impulse) / p.mass, (after.sum(), 1)),
                               rtol=1e-9)
    # halfway through, the pulse's integral is exactly half its impulse (it is symmetric)
    mid = int(round(0.65 * 500))
    np.testing.assert_allclose(res.vel[mid], 0.5 * np.array(gust.impulse) / p.mass, rtol=1e-9)


# ----- the integrator with wind on ---------------------------------------------------
def _lively_state(p):
    w0 = p.hover_rotor_speed
    return ([0.1, -0.2, 1.0, 0.5, 0.0, -0.3] + list(euler_to_quat(0.2, -0.1, 0.4))
            + [4.0, -3.0, 2.0] + [0.7 * w0, 1.2 * w0, 0.9 * w0, 1.1 * w0])


def test_rk4_keeps_its_fourth_order_with_wind_turbulence_and_a_gust():
    """One 0.4 s interval from t = 1.2 s, through turbulence and a gust on [1.3, 1.5] s, in N substeps."""
    p = nanoplus()
    interval = 0.4
    wind = Wind((3.0, -1.0, 0.5), 0.05, Turbulence(1.5, 0.3, 5), Gust(1.3, 0.2, (0.3, 0.2, -0.4)))
    plant = DisturbedPlant(p, "first_order", World(wind=wind), interval)
    s0 = _lively_state(p)
    w_des = [1.15 * p.hover_rotor_speed, 0.85 * p.hover_rotor_speed, 1.05 * p.hover_rotor_speed,
             0.95 * p.hover_rotor_speed]
    fine = np.array(plant.advance(s0, w_des, interval, 8192, 3))
    steps = [40, 80, 160, 320]
    errors = [np.abs(np.array(plant.advance(s0, w_des, interval, n, 3))[:13] - fine[:13]).max() for n in steps]
    slope = np.polyfit(np.log(interval / np.array(steps)), np.log(errors), 1)[0]
    assert 3.8 < slope < 4.2, (slope, errors)
    # the wind really acts: without it the same interval ends elsewhere
    calm = np.array(NanoplusDynamics(p, "first_order").advance(s0, w_des, interval, 320))
    assert np.abs(calm[:3] - fine[:3]).max() > 1e3 * errors[-1]


def test_a_windy_flight_agrees_with_solve_ivp():
    """The recorded rotor commands, replayed through DOP853 (rtol 1e-10) on the same equations and wind."""
    p = nanoplus()
    wind = Wind((2.0, -3.0, 0.0), 0.01, Turbulence(0.8, 0.5, 9), Gust(0.6, 0.3, (0.0, 0.4, 0.0)))
    world = World(wind=wind)
    res = simulate(_textbook_controller(), stay, p, t_final=1.5, world=world, **FREE)
    plant = DisturbedPlant(p, "first_order", world, 1.0 / res.control_rate_hz)

    def rhs(t, s, w_des):
        return plant.derivative_at(t, s.tolist(), w_des)

    s = np.concatenate([res.pos[0], res.vel[0], res.quat[0], res.omega[0], res.rotor_speeds[0]])
    worst = 0.0
    for k in range(len(res.time) - 1):
        w_des = [float(v) for v in res.rotor_speeds_commanded[k]]
        sol = solve_ivp(rhs, (res.time[k], res.time[k + 1]), s, method="DOP853", rtol=1e-10, atol=1e-12,
                        args=(w_des,))
        s = sol.y[:, -1]
        s[6:10] /= np.linalg.norm(s[6:10])
        worst = max(worst, float(np.linalg.norm(s[:3] - res.pos[k + 1])))
    assert worst < 1e-7, worst
    # and the wind moved it: the same commands in still air end up measurably elsewhere
    assert np.linalg.norm(res.vel[-1]) > 1e-3
