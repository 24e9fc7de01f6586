"""The course flightsim simulator's stepping, written again for the tests from its published rules.

Per 2 ms control step: the commanded rotor speeds are clipped to [rotor_speed_min,
rotor_speed_max], turned into rotor thrusts k_thrust w^2 and into [T, M] with the course's
to_TM matrix, held, and the rigid body (state x, v, q as i j k w, w) is integrated over the
step by scipy's RK45 with a first step of the whole step; the quaternion is renormalised after
it. The flight ends COMPLETE when |x - end| < 0.02 m and |v| <= 0.02 m/s (after 1 s when the
start is the end), and fails on |v| or |w| above 100 or 20 m from the desired position.
Independent of quadgrader's own integrator (reference/dynamics.py): numpy and scipy only.
"""
import math

import numpy as np
from scipy.integrate import solve_ivp

CRAZYFLIE = {"mass": 0.030, "Ixx": 1.43e-5, "Iyy": 1.43e-5, "Izz": 2.89e-5, "arm_length": 0.046,
             "rotor_speed_min": 0.0, "rotor_speed_max": 2500.0, "k_thrust": 2.3e-08, "k_drag": 7.8e-11}


def _s_dot(s, T, M, mass, inertia, inv_inertia):
    x, y, z, w = s[6:10]
    b3 = np.array([2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)])
    v_dot = (np.array([0.0, 0.0, -mass * 9.81]) + T * b3) / mass
    om = s[10:13]
    p, q, r = om
    # dq/dt for (i, j, k, w) = 1/2 q (x) (0, omega), plus the course's pull back to unit norm
    q_dot = 0.5 * np.array([w * p - z * q + y * r, z * p + w * q - x * r, -y * p + x * q + w * r,
                            -x * p - y * q - z * r])
    q_dot -= (np.sum(s[6:10] ** 2) - 1.0) * 2.0 * s[6:10]
    w_dot = inv_inertia @ (M - np.cross(om, inertia @ om))
    return np.concatenate([s[3:6], v_dot, q_dot, w_dot])


def fly_course(controller, trajectory, initial_state, params=CRAZYFLIE, t_final=60.0, dt=1 / 500):
    """(status, t at the end, number of steps) of a flight the course's way.

    controller, trajectory: built objects (update methods); initial_state: x, v, q (i j k w), w.
    """
    mass = params["mass"]
    inertia = np.diag([params["Ixx"], params["Iyy"], params["Izz"]])
    inv_inertia = np.linalg.inv(inertia)
    L, k = params["arm_length"], params["k_drag"] / params["k_thrust"]
    to_TM = np.array([[1, 1, 1, 1], [0, L, 0, -L], [-L, 0, L, 0], [k, -k, k, -k]])
    s = np.concatenate([initial_state[key] for key in ("x", "v", "q", "w")]).astype(float)
    end = np.asarray(trajectory.update(math.inf)["x"], dtype=float).ravel()
    min_time = 1.0 if np.array_equal(s[0:3], end) else 0.0
    n = 0
    while True:
        t = n * dt
        flat = {key: np.asarray(value, dtype=float).ravel() if key.startswith("x") else value
                for key, value in trajectory.update(t).items()}
        state = {"x": s[0:3].copy(), "v": s[3:6].copy(), "q": s[6:10].copy(), "w": s[10:13].copy()}
        speeds = np.asarray(controller.update(t, state, flat)["cmd_motor_speeds"], dtype=float).ravel()
        if np.any(np.abs(s[3:6]) > 100) or np.any(np.abs(s[10:13]) > 100):
            return "over", t, n
        if np.any(np.abs(s[0:3] - flat["x"]) > 20):
            return "fly_away", t, n
        if t >= min_time and np.linalg.norm(s[0:3] - end) < 0.02 and np.linalg.norm(s[3:6]) <= 0.02:
            return "complete", t, n
        if t >= t_final:
            return "timeout", t, n
        thrusts = params["k_thrust"] * np.clip(speeds, params["rotor_speed_min"], params["rotor_speed_max"]) ** 2
        TM = to_TM @ thrusts
        sol = solve_ivp(lambda _t, y: _s_dot(y, TM[0], TM[1:4], mass, inertia, inv_inertia), (0, dt), s,
                        first_step=dt)
        s = sol["y"][:, -1]
        s[6:10] /= np.linalg.norm(s[6:10])
        n += 1
