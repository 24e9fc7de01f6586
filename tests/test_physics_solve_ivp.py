"""One closed-loop flight agrees with scipy's solve_ivp driven by the same recorded commands.

The flight: a PD hover controller (handout, section 4.3) recovering from an
offset start, with first-order motors. The replay: the rotor-speed commands
recorded at each tick (after limits) are held constant over the tick, and
DOP853 at rtol 1e-10 integrates an independent, matrix-form statement of the
equations of motion (handout, equations 5-7) tick by tick. Our RK4 renormalises
the quaternion after every step; the exact solution keeps |q| = 1, so the
replay renormalises at each tick too, which changes it only at its own
tolerance level.
"""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from reference import nanoplus, simulate
from reference.dynamics import NanoplusDynamics
from reference.rotations import quat_to_rot

GOAL = (0.0, 0.0, 1.0)
START = {"pos": [0.4, -0.3, 0.8], "vel": [0.0, 0.2, 0.0]}


def pd_hover(qd, t, qn, params):
    """Equations (10), (13), (14): position PD to desired roll/pitch, attitude PD to moments (N, N m)."""
    s = qd[qn]
    m, g = params["mass"], params["gravity"]
    kp, kd = np.array([4.0, 4.0, 6.0]), np.array([3.0, 3.0, 4.0])
    acc = s.acc_des + kd * (s.vel_des - s.vel) + kp * (s.pos_des - s.pos)
    yaw = s.yaw_des
    roll_des = (acc[0] * math.sin(yaw) - acc[1] * math.cos(yaw)) / g
    pitch_des = (acc[0] * math.cos(yaw) + acc[1] * math.sin(yaw)) / g
    F = m * (g + acc[2])
    err = np.array([roll_des, pitch_des, yaw]) - s.euler
    rate_err = np.array([0.0, 0.0, s.yawdot_des]) - s.omega
    M = np.asarray(params["I"]) @ (np.array([150.0, 150.0, 60.0]) * err
                                   + np.array([20.0, 20.0, 12.0]) * rate_err)
    return F, M


def hold(t, qn):
    return {"pos": list(GOAL), "vel": [0, 0, 0], "acc": [0, 0, 0], "yaw": 0.0, "yawdot": 0.0}


def equations_of_motion(p):
    """ds/dt for the 17-state vector, written with matrices (independent of reference.dynamics)."""
    inertia, mixer = p.I, p.mixer
    e3 = np.array([0.0, 0.0, 1.0])

    def rhs(t, s, w_des):
        q, omega, w = s[6:10], s[10:13], s[13:17]
        u = mixer @ (p.kF * w ** 2)  # [u1, M] from equation (7)
        acc = -p.gravity * e3 + quat_to_rot(q) @ e3 * u[0] / p.mass
        omega_dot = np.linalg.solve(inertia, u[1:] - np.cross(omega, inertia @ omega))
        qw, qx, qy, qz = q
        q_dot = 0.5 * np.array([[-qx, -qy, -qz], [qw, -qz, qy], [qz, qw, -qx], [-qy, qx, qw]]) @ omega
        return np.concatenate([s[3:6], acc, q_dot, omega_dot, p.km * (w_des - w)])

    return rhs


def replay(p, res):
    """Positions (N, 3) of solve_ivp driven tick by tick by res.rotor_speeds_commanded."""
    rhs = equations_of_motion(p)
    s = np.concatenate([res.pos[0], res.vel[0], res.quat[0], res.omega[0], res.rotor_speeds[0]])
    out = [s[:3].copy()]
    for k in range(len(res.time) - 1):
        w_des = res.rotor_speeds_commanded[k]
        sol = solve_ivp(rhs, (res.time[k], res.time[k + 1]), s, method="DOP853",
                        rtol=1e-10, atol=1e-12, args=(w_des,))
        s = sol.y[:, -1]
        s[6:10] /= np.linalg.norm(s[6:10])
        out.append(s[:3].copy())
    return np.array(out)


@pytest.fixture(scope="module")
def flight():
    p = nanoplus()
    res = simulate(pd_hover, hold, p, t_final=3.0, initial_state=START, min_time=100.0)
    return p, res


def test_flight_is_a_real_manoeuvre(flight):
    p, res = flight
    assert res.exit_status == "timeout" and len(res.time) == 1501
    # It moved towards the goal and tilted to do so: not a trivial replay.
    assert np.linalg.norm(res.pos[-1] - GOAL) < 0.25 * np.linalg.norm(np.subtract(START["pos"], GOAL))
    assert np.abs(res.euler[:, :2]).max() > 0.05
    assert np.ptp(res.rotor_speeds_commanded) > 200


@pytest.fixture(scope="module")
def reference_positions(flight):
    p, res = flight
    return replay(p, res)


def test_agrees_with_solve_ivp(flight, reference_positions):
    """The flight as flown (one RK4 step per 2 ms tick) is within 1e-7 m of the reference."""
    p, res = flight
    err = np.linalg.norm(res.pos - reference_positions, axis=1).max()
    assert err < 1e-7, f"max position difference {err:.2e} m"


def test_same_equations_as_solve_ivp_at_fine_steps(flight, reference_positions):
    """With 16 substeps per tick the step error vanishes (h^4), so what is left are the equations."""
    p, res = flight
    dyn = NanoplusDynamics(p, "first_order")
    s = [float(v) for v in np.concatenate([res.pos[0], res.vel[0], res.quat[0], res.omega[0],
                                            res.rotor_speeds[0]])]
    pos = [s[:3]]
    for k in range(len(res.time) - 1):
        s = dyn.advance(s, [float(v) for v in res.rotor_speeds_commanded[k]], 1.0 / 500, 16)
        pos.append(s[:3])
    err = np.linalg.norm(np.array(pos) - reference_positions, axis=1).max()
    assert err < 1e-9, f"max position difference {err:.2e} m"


def test_the_same_flight_twice_is_bit_identical(flight):
    p, res = flight
    again = simulate(pd_hover, hold, p, t_final=3.0, initial_state=START, min_time=100.0)
    for name in ("pos", "vel", "quat", "omega", "rotor_speeds", "thrust", "moment"):
        assert np.array_equal(getattr(res, name), getattr(again, name)), name
