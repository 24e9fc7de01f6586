"""Attitude conversions: unit quaternions (w, x, y, z) and the handout's Z-X-Y Euler angles.

Conventions (handout, section 3.4):
    R = Rz(yaw) @ Rx(roll) @ Ry(pitch) maps body components to world components
    (equation 3). Euler angles are returned as (roll phi, pitch theta, yaw psi),
    in rad, in the order the course simulator puts them in ``qd{qn}.euler``.
    The quaternion q = (w, x, y, z) is the same rotation, body to world.
"""
from __future__ import annotations

import math

import numpy as np


def quat_to_rot(q) -> np.ndarray:
    """Rotation matrix (body to world) of the quaternion q = (w, x, y, z), normalised first."""
    w, x, y, z = (float(v) for v in q)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def rot_to_quat(R) -> np.ndarray:
    """Unit quaternion (w, x, y, z), w >= 0, of a rotation matrix (Shepperd's method)."""
    R = np.asarray(R, dtype=float)
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    if tr > 0:
        s = 2.0 * math.sqrt(1.0 + tr)
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    elif R[0, 0] > R[1, 1] and R[0, 0] > R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        q = [(R[2, 1] - R[1, 2]) / s, 0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s]
    elif R[1, 1] > R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2])
        q = [(R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1])
        q = [(R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return -q if q[0] < 0 else q


def euler_to_rot(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Equation (3): body-to-world rotation of Z-X-Y Euler angles (rad)."""
    cf, sf = math.cos(roll), math.sin(roll)
    ct, st = math.cos(pitch), math.sin(pitch)
    cp, sp = math.cos(yaw), math.sin(yaw)
    return np.array([
        [cp * ct - sf * sp * st, -cf * sp, cp * st + ct * sf * sp],
        [ct * sp + cp * sf * st, cf * cp, sp * st - cp * ct * sf],
        [-cf * st, sf, cf * ct],
    ])


def rot_to_euler(R) -> np.ndarray:
    """Inverse of equation (3): (roll, pitch, yaw) in rad, roll in [-pi/2, pi/2]."""
    R = np.asarray(R, dtype=float)
    roll = math.asin(max(-1.0, min(1.0, R[2, 1])))
    pitch = math.atan2(-R[2, 0], R[2, 2])
    yaw = math.atan2(-R[0, 1], R[1, 1])
    return np.array([roll, pitch, yaw])


def quat_to_euler(q) -> np.ndarray:
    """(roll, pitch, yaw), rad, of the quaternion (w, x, y, z)."""
    w, x, y, z = (float(v) for v in q)
    return np.array(euler_of_quat(w, x, y, z))


def euler_of_quat(w: float, x: float, y: float, z: float) -> tuple:
    """quat_to_euler on four floats, as a tuple: the simulation loop's per-tick form,
    without an array to build and take apart again."""
    n2 = w * w + x * x + y * y + z * z
    r21 = 2.0 * (y * z + w * x) / n2
    r20 = 2.0 * (x * z - w * y) / n2
    r22 = 1.0 - 2.0 * (x * x + y * y) / n2
    r01 = 2.0 * (x * y - w * z) / n2
    r11 = 1.0 - 2.0 * (x * x + z * z) / n2
    return math.asin(max(-1.0, min(1.0, r21))), math.atan2(-r20, r22), math.atan2(-r01, r11)


def euler_to_quat(roll: float, pitch: float, yaw: float) -> np.ndarray:
    return rot_to_quat(euler_to_rot(roll, pitch, yaw))


def euler_rates_to_body_rates(euler, euler_rates) -> np.ndarray:
    """Equation (4): body rates (p, q, r), rad/s, from (roll, pitch, yaw) and their derivatives."""
    roll, pitch, _ = euler
    cf, sf = math.cos(roll), math.sin(roll)
    ct, st = math.cos(pitch), math.sin(pitch)
    W = np.array([[ct, 0.0, -cf * st],
                  [0.0, 1.0, sf],
                  [st, 0.0, cf * ct]])
    return W @ np.asarray(euler_rates, dtype=float)
