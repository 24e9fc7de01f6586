"""Attitude conversions against the handout: equation (3) (Z-X-Y Euler) and equation (4) (rates).

Equation (3) is rebuilt here as the product of elementary rotations
Rz(yaw) Rx(roll) Ry(pitch); equation (4) is checked against the definition of
body rates, skew(w) = R^T dR/dt, by a central finite difference of R along a
smooth Euler-angle path.
"""
import math

import numpy as np
import pytest

from reference.rotations import (euler_rates_to_body_rates, euler_to_quat, euler_to_rot,
                                 quat_to_euler, quat_to_rot, rot_to_euler, rot_to_quat)

RNG = np.random.default_rng(2026)


def Rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def random_euler(n=200):
    """(roll, pitch, yaw), rad: roll within (-pi/2, pi/2), the range the inverse returns."""
    return np.column_stack([RNG.uniform(-1.5, 1.5, n), RNG.uniform(-3.1, 3.1, n),
                            RNG.uniform(-3.1, 3.1, n)])


def axis_angle(axis, angle):
    """Rodrigues' formula, body to world."""
    k = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def skew_to_vector(S):
    return np.array([S[2, 1], S[0, 2], S[1, 0]])


def test_equation_3_is_yaw_then_roll_then_pitch():
    for roll, pitch, yaw in random_euler():
        np.testing.assert_allclose(euler_to_rot(roll, pitch, yaw), Rz(yaw) @ Rx(roll) @ Ry(pitch),
                                   atol=1e-15)


def test_equation_3_entries_as_printed():
    roll, pitch, yaw = 0.3, -0.7, 2.1
    cf, sf, ct, st, cp, sp = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    R = euler_to_rot(roll, pitch, yaw)
    assert R[0, 0] == pytest.approx(cp * ct - sf * sp * st)
    assert R[1, 2] == pytest.approx(sp * st - cp * ct * sf)
    assert R[2, 1] == pytest.approx(sf)
    assert R[2, 0] == pytest.approx(-cf * st)


def test_euler_round_trips():
    for e in random_euler():
        np.testing.assert_allclose(rot_to_euler(euler_to_rot(*e)), e, atol=1e-12)
        q = euler_to_quat(*e)
        assert abs(np.linalg.norm(q) - 1) < 1e-15 and q[0] >= 0
        np.testing.assert_allclose(quat_to_euler(q), e, atol=1e-12)
        np.testing.assert_allclose(quat_to_euler(-q), e, atol=1e-12)  # q and -q are one rotation
        np.testing.assert_allclose(quat_to_rot(q), euler_to_rot(*e), atol=1e-15)


def test_quaternion_matrix_round_trip_in_every_branch():
    # Angles near pi make each diagonal element the largest in turn (all of Shepperd's cases).
    for axis in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, -2, 0.5]):
        for angle in (0.1, 1.0, 2.5, 3.1, math.pi):
            R = axis_angle(axis, angle)
            q = rot_to_quat(R)
            np.testing.assert_allclose(quat_to_rot(q), R, atol=1e-14)
            # And the quaternion is the standard one of an axis-angle rotation.
            k = np.asarray(axis, float) / np.linalg.norm(axis)
            expected = np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * k])
            if expected[0] < 0 or (expected[0] == 0 and q @ expected < 0):
                expected = -expected
            np.testing.assert_allclose(q, expected, atol=1e-14)


def test_quat_to_rot_normalises():
    q = np.array([0.9, 0.1, -0.3, 0.2])
    np.testing.assert_allclose(quat_to_rot(3.7 * q), quat_to_rot(q / np.linalg.norm(q)), atol=1e-15)


def test_equation_4_matches_the_derivative_of_R():
    """skew(p, q, r) = R^T dR/dt along a smooth Euler path, dR/dt by central differences."""

    def path(t):
        return np.array([0.4 * math.sin(1.3 * t) + 0.1, 0.5 * math.cos(0.7 * t) - 0.2, 1.5 * t - 0.4])

    def rates(t):
        return np.array([0.52 * math.cos(1.3 * t), -0.35 * math.sin(0.7 * t), 1.5])

    h = 1e-5
    for t in np.linspace(0.0, 4.0, 41):
        dR = (euler_to_rot(*path(t + h)) - euler_to_rot(*path(t - h))) / (2 * h)
        S = euler_to_rot(*path(t)).T @ dR
        np.testing.assert_allclose(S, -S.T, atol=1e-9)  # really a skew matrix
        np.testing.assert_allclose(euler_rates_to_body_rates(path(t), rates(t)), skew_to_vector(S),
                                   atol=1e-9)


def test_equation_4_single_rates():
    """Pure yaw rate at zero roll and pitch is a body r; pure pitch rate is a body q."""
    np.testing.assert_allclose(euler_rates_to_body_rates([0, 0, 0.3], [0, 0, 2.0]), [0, 0, 2.0])
    np.testing.assert_allclose(euler_rates_to_body_rates([0, 0, 0.3], [0, 1.5, 0]), [0, 1.5, 0])
