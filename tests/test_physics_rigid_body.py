"""Torque-free rigid body: world angular momentum R I w and rotational energy are conserved.

The rotors of the model always push with at least minF, so no command through
``rotor_command`` gives a zero wrench. The test therefore drives
``NanoplusDynamics.advance`` directly with the rotor speeds (state and command)
at zero: the thrust, the rotor moments and the motor lag term are then exactly
zero, while every line of the derivative and the RK4 step used in flight still
runs, gyroscopic term and full inertia matrix included. Gravity acts only on
the centre of mass and does not enter the attitude.
"""
import math

import numpy as np
import pytest

from reference import nanoplus
from reference.dynamics import NanoplusDynamics
from reference.rotations import euler_to_quat, quat_to_rot

TICK_S = 0.002  # the default 500 Hz control tick, one RK4 step each
ZERO_ROTORS = [0.0, 0.0, 0.0, 0.0]


def spin(omega0, duration_s, quat0=(1.0, 0.0, 0.0, 0.0), substeps=1):
    """States (K, 17) every tick of a torque-free spin starting at omega0 (rad/s, body)."""
    dyn = NanoplusDynamics(nanoplus(), "first_order")
    s = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, *quat0, *omega0, *ZERO_ROTORS]
    states = [s]
    for _ in range(round(duration_s / TICK_S)):
        s = dyn.advance(s, ZERO_ROTORS, TICK_S, substeps)
        states.append(s)
    return np.array(states)


def momentum_and_energy(states, inertia):
    L = np.array([quat_to_rot(x[6:10]) @ inertia @ x[10:13] for x in states])
    E = np.array([0.5 * x[10:13] @ inertia @ x[10:13] for x in states])
    return L, E


def test_inertia_is_the_full_handout_matrix():
    inertia = nanoplus().I
    assert inertia[0, 2] == inertia[2, 0] == 2.55e-6
    # So body axes are not principal: a spin about b1 is not steady.
    assert np.linalg.norm(np.cross([1.0, 0, 0], inertia @ [1.0, 0, 0])) > 0


def test_torque_free_spin_conserves_momentum_and_energy():
    inertia = nanoplus().I
    # An axis far from every principal axis, at a brisk 5 rad/s.
    omega0 = 5.0 * np.array([0.6, 0.5, 0.62]) / np.linalg.norm([0.6, 0.5, 0.62])
    q0 = euler_to_quat(0.3, -0.2, 1.0)
    states = spin(omega0, 10.0, q0)
    L, E = momentum_and_energy(states, inertia)
    rel_L = np.linalg.norm(L - L[0], axis=1).max() / np.linalg.norm(L[0])
    rel_E = np.abs(E - E[0]).max() / E[0]
    assert rel_L < 1e-8, f"angular momentum drifted by {rel_L:.2e} (relative)"
    assert rel_E < 1e-8, f"rotational energy drifted by {rel_E:.2e} (relative)"
    # The body rates really do move (it is not a trivial steady spin) ...
    assert np.linalg.norm(states[:, 10:13] - omega0, axis=1).max() > 0.1
    # ... the centre of mass falls freely, and the rotors stay at rest.
    t = 10.0
    assert states[-1, 2] == pytest.approx(-0.5 * 9.81 * t ** 2, rel=1e-12)
    assert np.all(states[:, 13:17] == 0.0)


def test_intermediate_axis_spin_tumbles_but_conserves():
    """Near the intermediate principal axis the spin flips (Dzhanibekov); invariants still hold."""
    inertia = nanoplus().I
    vals, vecs = np.linalg.eigh(inertia)
    axis = vecs[:, 1] + 1e-3 * vecs[:, 0]
    omega0 = 6.0 * axis / np.linalg.norm(axis)
    states = spin(omega0, 10.0)
    L, E = momentum_and_energy(states, inertia)
    assert np.linalg.norm(L - L[0], axis=1).max() / np.linalg.norm(L[0]) < 1e-8
    assert np.abs(E - E[0]).max() / E[0] < 1e-8
    along = states[:, 10:13] @ vecs[:, 1]
    assert along.min() < -0.5 * along[0], "the intermediate-axis spin should flip"


def test_a_gyroscopic_sign_error_would_be_caught():
    """Flipping the sign of w x (I w) must break the conservation the tests above check."""

    class WrongGyro(NanoplusDynamics):
        def derivative(self, s, w_des):
            d = super().derivative(s, w_des)
            p, q, r = s[10:13]
            h = self.params.I @ np.array([p, q, r])
            extra = self.params.invI @ (2.0 * np.cross([p, q, r], h))
            d[10:13] = [d[10] + extra[0], d[11] + extra[1], d[12] + extra[2]]
            return d

    def rk4(f, s, h):
        """A plain RK4 step on lists, so the wrong derivative above is what gets integrated."""
        k1 = f(s)
        k2 = f([a + 0.5 * h * b for a, b in zip(s, k1)])
        k3 = f([a + 0.5 * h * b for a, b in zip(s, k2)])
        k4 = f([a + h * b for a, b in zip(s, k3)])
        return [a + h / 6 * (b + 2 * (c + d) + e) for a, b, c, d, e in zip(s, k1, k2, k3, k4)]

    inertia = nanoplus().I
    wrong = WrongGyro(nanoplus(), "first_order")
    right = NanoplusDynamics(nanoplus(), "first_order")
    start = [0.0] * 6 + list(euler_to_quat(0.3, -0.2, 1.0)) + [3.0, 2.5, 3.1] + ZERO_ROTORS
    drift = {}
    for name, dyn in (("wrong", wrong), ("right", right)):
        s, states = start, [start]
        for _ in range(500):
            s = rk4(lambda x: dyn.derivative(x, ZERO_ROTORS), s, TICK_S)
            states.append(s)
        L, _ = momentum_and_energy(np.array(states), inertia)
        drift[name] = np.linalg.norm(L - L[0], axis=1).max() / np.linalg.norm(L[0])
    assert drift["wrong"] > 1e-3
    assert drift["right"] < 1e-8


def test_quaternion_stays_unit_while_tumbling():
    states = spin([20.0, -13.0, 31.0], 5.0, euler_to_quat(0.1, 0.2, 0.3))
    norms = np.linalg.norm(states[:, 6:10], axis=1)
    assert np.abs(norms - 1.0).max() < 1e-14


def test_quaternion_derivative_keeps_the_norm():
    """d|q|^2/dt = 2 q . dq/dt = 0 for any q and w: the kinematics never pull q off the sphere."""
    dyn = NanoplusDynamics(nanoplus())
    rng = np.random.default_rng(7)
    for _ in range(20):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        w = rng.normal(scale=10.0, size=3)
        s = [0.0] * 6 + list(q) + list(w) + [1000.0] * 4
        dq = np.array(dyn.derivative(s, [1000.0] * 4)[6:10])
        assert abs(q @ dq) < 1e-14
        # and it is 1/2 q (x) (0, w), written out as a matrix product
        qw, qx, qy, qz = q
        omega_mat = np.array([[-qx, -qy, -qz], [qw, -qz, qy], [qz, qw, -qx], [-qy, qx, qw]])
        np.testing.assert_allclose(dq, 0.5 * omega_mat @ w, atol=1e-14)


def test_flight_quaternions_are_unit():
    from reference import simulate

    def wobble(qd, t, qn, params):
        m, g = params["mass"], params["gravity"]
        return m * g, [2e-4 * math.sin(7 * t), 1e-4 * math.cos(5 * t), 3e-5]

    def here(t, qn):
        return {"pos": [0, 0, 1], "vel": [0, 0, 0], "acc": [0, 0, 0], "yaw": 0.0, "yawdot": 0.0}

    res = simulate(wobble, here, nanoplus(), t_final=2.0, min_time=10.0, fly_away_m=1e6,
                   max_spin=1e6, max_speed=1e6)
    assert len(res.time) == 1001
    assert np.abs(np.linalg.norm(res.quat, axis=1) - 1.0).max() < 1e-14
    assert np.abs(res.omega).max() > 0.1  # it did rotate
